package org.shadeweaver.search;

/**
 * How coercion paths are ranked. {@link #PAPER} is the AST paper's (fewest steps, then lowest cost:
 * "a short coercion path is likely semantically closer"); {@link #CHEAPEST} ranks by lowest total
 * cost, then fewest steps. Remaining ties go to the earlier coercions in library order.
 */
public enum SearchOrder {
  /** Fewest steps, then lowest cost: the AST paper's order and the default. */
  PAPER("paper"),
  /** Lowest cost, then fewest steps ({@code --coercion-order cheapest}). */
  CHEAPEST("cheapest");

  private final String label;

  SearchOrder(String label) {
    this.label = label;
  }

  /** {@return the name the command line's {@code --coercion-order} takes} */
  public String label() {
    return label;
  }

  /**
   * {@return the order of that name, or null for any other}
   *
   * @param name {@code paper} or {@code cheapest}
   */
  public static SearchOrder named(String name) {
    for (SearchOrder o : values()) if (o.label.equals(name)) return o;
    return null;
  }

  /**
   * Compares two (steps, cost) pairs in this order.
   *
   * @param stepsA the first path's number of coercions
   * @param costA the first path's total cost
   * @param stepsB the second path's number of coercions
   * @param costB the second path's total cost
   * @return negative when the first ranks first, positive when the second does, 0 on a tie
   */
  public int compare(int stepsA, int costA, int stepsB, int costB) {
    if (this == PAPER) {
      return stepsA != stepsB ? Integer.compare(stepsA, stepsB) : Integer.compare(costA, costB);
    }
    return costA != costB ? Integer.compare(costA, costB) : Integer.compare(stepsA, stepsB);
  }
}
