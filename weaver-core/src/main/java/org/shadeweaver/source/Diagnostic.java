package org.shadeweaver.source;

/**
 * One problem found in the input, printed as {@code path:line:col: error[CODE]: message} followed
 * by the source line and a caret under the column, the form editors and CI annotators parse.
 *
 * @param severity whether it stops the pipeline
 * @param code the stable code, such as {@code T005}
 * @param position where the problem is
 * @param message what is wrong, in words; over-long words are shortened
 * @param sourceLine the line the position is on, quoted under the headline, or "" for none
 */
public record Diagnostic(
    Severity severity, DiagnosticCode code, Position position, String message, String sourceLine) {
  /**
   * Checks that the diagnostic is complete and shortens the message's over-long words.
   *
   * @param severity whether it stops the pipeline
   * @param code the stable code, such as {@code T005}
   * @param position where the problem is
   * @param message what is wrong, in words; over-long words are shortened
   * @param sourceLine the line the position is on, quoted under the headline, or "" for none
   */
  public Diagnostic {
    if (severity == null || code == null || position == null || message == null) {
      throw new IllegalArgumentException("incomplete diagnostic");
    }
    sourceLine = sourceLine == null ? "" : sourceLine;
    message = shorten(message);
  }

  /** {@return whether this diagnostic is an error rather than a warning} */
  public boolean isError() {
    return severity == Severity.ERROR;
  }

  /**
   * The first line alone: {@code path:line:col: error[CODE]: message}. Control characters in the
   * message (user text such as a name) are shown as {@code ?}, so a diagnostic cannot move a
   * terminal's cursor or start a line of its own.
   *
   * @return the headline
   */
  public String headline() {
    return position
        + ": "
        + severity.label()
        + "["
        + code.code()
        + "]: "
        + printable(message, true);
  }

  /**
   * The headline, then the quoted source line and a caret when the position has a line. A long line
   * is quoted around the column only ({@link Limits#MAX_QUOTED_LINE} characters, cuts marked {@code
   * ...}), so one diagnostic stays short whatever the line.
   *
   * @return the whole diagnostic, one to three lines
   */
  public String format() {
    StringBuilder out = new StringBuilder(headline());
    if (position.line() > 0 && !sourceLine.isEmpty()) {
      String shown = printable(sourceLine.replace('\t', ' '), false);
      int caret = Math.max(1, Math.min(position.column(), shown.length() + 1));
      if (shown.length() > Limits.MAX_QUOTED_LINE) {
        int start =
            Math.max(
                0,
                Math.min(
                    caret - 1 - Limits.MAX_QUOTED_LINE / 2,
                    shown.length() - Limits.MAX_QUOTED_LINE));
        int end = Math.min(shown.length(), start + Limits.MAX_QUOTED_LINE);
        String head = start > 0 ? "..." : "";
        shown = head + shown.substring(start, end) + (end < shown.length() ? "..." : "");
        caret = caret - start + head.length();
      }
      out.append('\n').append("    ").append(shown).append('\n').append("    ");
      out.append(" ".repeat(caret - 1)).append('^');
    }
    return out.toString();
  }

  /**
   * {@code message} kept short whatever user text it quotes: every over-long word cut (see {@link
   * #shortenWords}), then, if it is still over {@link Limits#MAX_MESSAGE} characters (a quoted name
   * of many words), its middle replaced by {@code ...}.
   */
  static String shorten(String message) {
    String words = shortenWords(message);
    if (words.length() <= Limits.MAX_MESSAGE) return words;
    int tail = Limits.MAX_MESSAGE / 4;
    int head = Limits.MAX_MESSAGE - tail - 3;
    return words.substring(0, head) + "..." + words.substring(words.length() - tail);
  }

  /**
   * {@code message} with every word (a run without spaces, such as a quoted name) longer than
   * {@link Limits#MAX_MESSAGE_WORD} cut in the middle and marked {@code ...}: a message names user
   * text, and a name may be as long as a line, so this keeps every diagnostic short.
   */
  static String shortenWords(String message) {
    int keep = Limits.MAX_MESSAGE_WORD / 2;
    StringBuilder out = null;
    int i = 0;
    while (i < message.length()) {
      int end = i;
      while (end < message.length() && !Character.isWhitespace(message.charAt(end))) end++;
      boolean cut = end - i > Limits.MAX_MESSAGE_WORD;
      if (cut && out == null) out = new StringBuilder(message.substring(0, i));
      if (out != null) {
        if (cut) {
          out.append(message, i, i + keep).append("...").append(message, end - keep, end);
        } else {
          out.append(message, i, end);
        }
      }
      int space = end;
      while (space < message.length() && Character.isWhitespace(message.charAt(space))) space++;
      if (out != null) out.append(message, end, space);
      i = space;
    }
    return out == null ? message : out.toString();
  }

  /** {@code text} with control characters as {@code ?}; line feeds stay when {@code lines}. */
  static String printable(String text, boolean lines) {
    StringBuilder out = null;
    for (int i = 0; i < text.length(); i++) {
      char c = text.charAt(i);
      boolean bad =
          (c < 0x20 && c != '\t' && !(lines && c == '\n'))
              || c == 0x7F
              || (c >= 0x80 && c < 0xA0)
              || c == '\u2028'
              || c == '\u2029';
      if (bad && out == null) out = new StringBuilder(text.substring(0, i));
      if (out != null) out.append(bad ? '?' : c);
    }
    return out == null ? text : out.toString();
  }
}
