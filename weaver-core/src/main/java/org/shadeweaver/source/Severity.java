package org.shadeweaver.source;

/** How bad a diagnostic is: errors stop the pipeline after their phase, warnings do not. */
public enum Severity {
  ERROR("error"),
  WARNING("warning");

  private final String label;

  Severity(String label) {
    this.label = label;
  }

  public String label() {
    return label;
  }
}
