package org.shadeweaver.atoms;

/** Where a global comes from: the application, the vertex stage, or the mesh. */
public enum GlobalKind {
  /** Set by the application, the same for every vertex and pixel of a draw. */
  UNIFORM("uniform"),
  /** Written by the vertex stage and interpolated for the fragment stage. */
  VARYING("varying"),
  /** Read from the mesh, per vertex. */
  ATTRIBUTE("attribute");

  private final String directive;

  GlobalKind(String directive) {
    this.directive = directive;
  }

  /**
   * {@return the atom-file word that declares a global of this kind: {@code @uniform} without its
   * {@code @}}
   */
  public String directive() {
    return directive;
  }
}
