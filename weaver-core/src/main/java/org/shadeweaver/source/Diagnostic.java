package org.shadeweaver.source;

/**
 * One problem found in the input, printed as {@code path:line:col: error[CODE]: message} followed
 * by the source line and a caret under the column, the form editors and CI annotators parse.
 */
public record Diagnostic(
    Severity severity, DiagnosticCode code, Position position, String message, String sourceLine) {
  public Diagnostic {
    if (severity == null || code == null || position == null || message == null) {
      throw new IllegalArgumentException("incomplete diagnostic");
    }
    sourceLine = sourceLine == null ? "" : sourceLine;
  }

  public boolean isError() {
    return severity == Severity.ERROR;
  }

  /** The first line alone: {@code path:line:col: error[CODE]: message}. */
  public String headline() {
    return position + ": " + severity.label() + "[" + code.code() + "]: " + message;
  }

  /** The headline, then the quoted source line and a caret when the position has a line. */
  public String format() {
    StringBuilder out = new StringBuilder(headline());
    if (position.line() > 0 && !sourceLine.isEmpty()) {
      String shown = sourceLine.replace('\t', ' ');
      out.append('\n').append("    ").append(shown).append('\n').append("    ");
      int caret = Math.max(1, Math.min(position.column(), shown.length() + 1));
      out.append(" ".repeat(caret - 1)).append('^');
    }
    return out.toString();
  }
}
