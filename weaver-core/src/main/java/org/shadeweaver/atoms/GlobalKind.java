package org.shadeweaver.atoms;

/** Where a global comes from: the application, the vertex stage, or the mesh. */
public enum GlobalKind {
  UNIFORM("uniform"),
  VARYING("varying"),
  ATTRIBUTE("attribute");

  private final String directive;

  GlobalKind(String directive) {
    this.directive = directive;
  }

  public String directive() {
    return directive;
  }
}
