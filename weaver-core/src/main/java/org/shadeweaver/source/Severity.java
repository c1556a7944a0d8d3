package org.shadeweaver.source;

/** How bad a diagnostic is: errors stop the pipeline after their phase, warnings do not. */
public enum Severity {
  /** A problem the weave cannot go past: no output, a non-zero exit. */
  ERROR("error"),
  /** A problem worth knowing about; the weave still succeeds. */
  WARNING("warning");

  private final String label;

  Severity(String label) {
    this.label = label;
  }

  /** {@return the word printed in a diagnostic: {@code error} or {@code warning}} */
  public String label() {
    return label;
  }
}
