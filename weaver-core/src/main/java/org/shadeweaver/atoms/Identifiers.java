package org.shadeweaver.atoms;

import java.util.LinkedHashSet;
import java.util.Map;
import java.util.Set;

/**
 * The identifier tokens of C-family source text, found without parsing: comments and numbers are
 * skipped, and a name right after {@code .} is a member or swizzle, never a variable. This is all
 * the weaver, a preprocessor like the paper's, needs to rename a body.
 */
public final class Identifiers {
  private Identifiers() {}

  /**
   * Every variable-position identifier in {@code text}, in first-appearance order.
   *
   * @param text GLSL source text
   * @return the identifiers
   */
  public static Set<String> in(String text) {
    Set<String> out = new LinkedHashSet<>();
    scan(text, (start, end) -> out.add(text.substring(start, end)));
    return out;
  }

  /**
   * The identifiers of {@code text} in call position: followed, after blanks, by {@code (}.
   *
   * @param text GLSL source text
   * @return the called names, in first-appearance order
   */
  public static Set<String> calls(String text) {
    Set<String> out = new LinkedHashSet<>();
    scan(
        text,
        (start, end) -> {
          int j = end;
          while (j < text.length() && Character.isWhitespace(text.charAt(j))) j++;
          if (j < text.length() && text.charAt(j) == '(') out.add(text.substring(start, end));
        });
    return out;
  }

  /**
   * {@code text} with each variable-position identifier in {@code renames} replaced.
   *
   * @param text GLSL source text
   * @param renames old name to new name
   * @return the renamed text
   */
  public static String rename(String text, Map<String, String> renames) {
    if (renames.isEmpty()) return text;
    StringBuilder out = new StringBuilder(text.length() + 16);
    int[] copied = {0};
    scan(
        text,
        (start, end) -> {
          String replacement = renames.get(text.substring(start, end));
          if (replacement != null) {
            out.append(text, copied[0], start).append(replacement);
            copied[0] = end;
          }
        });
    out.append(text, copied[0], text.length());
    return out.toString();
  }

  interface Visitor {
    void identifier(int start, int end);
  }

  static void scan(String text, Visitor visitor) {
    int n = text.length();
    int i = 0;
    while (i < n) {
      char c = text.charAt(i);
      if (c == '/' && i + 1 < n && text.charAt(i + 1) == '/') {
        while (i < n && text.charAt(i) != '\n') i++;
      } else if (c == '/' && i + 1 < n && text.charAt(i + 1) == '*') {
        int close = text.indexOf("*/", i + 2);
        i = close < 0 ? n : close + 2;
      } else if (Character.isDigit(c)
          || (c == '.' && i + 1 < n && Character.isDigit(text.charAt(i + 1)))) {
        // A number, with its fraction, exponent and suffix: 1.0, .5e-3, 2u, 1.0f, 0x1F.
        i++;
        while (i < n) {
          char d = text.charAt(i);
          if (Character.isLetterOrDigit(d) || d == '.' || d == '_') {
            i++;
          } else if ((d == '+' || d == '-')
              && (text.charAt(i - 1) == 'e' || text.charAt(i - 1) == 'E')
              && !text.startsWith("0x", i - 2)) {
            i++;
          } else {
            break;
          }
        }
      } else if (Character.isLetter(c) || c == '_') {
        int start = i;
        while (i < n && (Character.isLetterOrDigit(text.charAt(i)) || text.charAt(i) == '_')) i++;
        if (!afterDot(text, start)) visitor.identifier(start, i);
      } else {
        i++;
      }
    }
  }

  private static boolean afterDot(String text, int start) {
    int j = start - 1;
    while (j >= 0 && Character.isWhitespace(text.charAt(j))) j--;
    return j >= 0 && text.charAt(j) == '.';
  }
}
