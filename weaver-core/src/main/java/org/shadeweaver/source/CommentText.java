package org.shadeweaver.source;

/**
 * Makes user text (a shader, feature, node or atom name, a file path, an atom's documentation) safe
 * to write inside a GLSL {@code //} comment: the result holds no character that ends the comment
 * early and does not end in a backslash, which would continue the comment onto the next line and
 * swallow the statement there. Anything that writes user text into a comment of the woven shader
 * calls {@link #escape(String)}.
 */
public final class CommentText {
  private CommentText() {}

  /**
   * {@code text} on one line: each line break (CR, LF, NEL, U+2028, U+2029) and other control
   * character becomes a space (a tab stays), trailing blanks are dropped, and a trailing backslash
   * is followed by a full stop. Text that needs none of this is returned as it is.
   *
   * @param text user text, or null for none
   * @return the text, safe in a {@code //} comment
   */
  public static String escape(String text) {
    if (text == null) return "";
    if (isSafe(text)) return text;
    StringBuilder out = new StringBuilder(text.length() + 1);
    for (int i = 0; i < text.length(); i++) {
      char c = text.charAt(i);
      out.append(breaksComment(c) ? ' ' : c);
    }
    int end = out.length();
    while (end > 0 && (out.charAt(end - 1) == ' ' || out.charAt(end - 1) == '\t')) end--;
    out.setLength(end);
    if (end > 0 && out.charAt(end - 1) == '\\') out.append('.');
    return out.toString();
  }

  /**
   * True when {@code text} can be written into a {@code //} comment as it is: no line break or
   * control character, and no backslash at its end (blanks after it do not count: some
   * preprocessors join a line that ends in a backslash and blanks, too).
   *
   * @param text user text
   * @return whether it is safe as it is
   */
  public static boolean isSafe(String text) {
    for (int i = 0; i < text.length(); i++) if (breaksComment(text.charAt(i))) return false;
    int end = text.length();
    while (end > 0 && (text.charAt(end - 1) == ' ' || text.charAt(end - 1) == '\t')) end--;
    return end == 0 || text.charAt(end - 1) != '\\';
  }

  /**
   * True for a character that must not appear on a comment line: a line break or a control.
   *
   * @param c a character
   * @return whether it must be replaced in a comment
   */
  public static boolean breaksComment(char c) {
    return (c < 0x20 && c != '\t') || c == 0x7F || c == '\u0085' || c == '\u2028' || c == '\u2029';
  }
}
