package org.shadeweaver.atoms;

/**
 * How an atom's computation behaves under a change of space (space-free paper, section 2.1). It
 * decides which spaces the weaver may pick for an atom whose params share a basis variable.
 */
public enum Operation {
  /** Does not change with the space: scalar and colour operations. */
  INDEPENDENT("independent"),
  /**
   * Needs its vectors in one space, but measures no angle or length (sums, differences): any space
   * works, and the work is affine, so it may run per vertex and be interpolated.
   */
  DEPENDENT("dependent"),
  /**
   * Measures angles or lengths (dot products, normalization): only spaces with the viewer's metric,
   * those reached from eye space through unitary transforms.
   */
  METRIC("metric");

  private final String label;

  Operation(String label) {
    this.label = label;
  }

  /** {@return the word {@code @operation} takes} */
  public String label() {
    return label;
  }

  /**
   * The operation of that label, or null.
   *
   * @param label {@code independent}, {@code dependent} or {@code metric}
   * @return the operation, or null for any other word
   */
  public static Operation named(String label) {
    for (Operation o : values()) if (o.label.equals(label)) return o;
    return null;
  }
}
