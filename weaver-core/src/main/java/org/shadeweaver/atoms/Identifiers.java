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
    return Tokens.of(text).rename(renames);
  }

  /**
   * The variable-position identifiers of one text and where they are, found once: a weave renames
   * the body of an atom for every node that uses it, and each scan made a string per identifier.
   */
  public static final class Tokens {
    private final String text;
    private final int[] starts;
    private final int[] ends;
    private final String[] names;

    private Tokens(String text, int[] starts, int[] ends, String[] names) {
      this.text = text;
      this.starts = starts;
      this.ends = ends;
      this.names = names;
    }

    /**
     * Finds the identifiers of {@code text} once.
     *
     * @param text GLSL source text
     * @return its variable-position identifiers and where they are
     */
    public static Tokens of(String text) {
      java.util.List<int[]> spans = new java.util.ArrayList<>();
      scan(text, (start, end) -> spans.add(new int[] {start, end}));
      int[] starts = new int[spans.size()];
      int[] ends = new int[spans.size()];
      String[] names = new String[spans.size()];
      // One string per distinct name, so each name's hash is computed once.
      Map<String, String> distinct = new java.util.HashMap<>();
      for (int i = 0; i < starts.length; i++) {
        starts[i] = spans.get(i)[0];
        ends[i] = spans.get(i)[1];
        String name = text.substring(starts[i], ends[i]);
        names[i] = distinct.computeIfAbsent(name, k -> k);
      }
      return new Tokens(text, starts, ends, names);
    }

    /**
     * The text with each variable-position identifier in {@code renames} replaced, as {@link
     * Identifiers#rename} gives it.
     *
     * @param renames old name to new name
     * @return the renamed text
     */
    public String rename(Map<String, String> renames) {
      if (renames.isEmpty()) return text;
      StringBuilder out = null;
      int copied = 0;
      for (int i = 0; i < names.length; i++) {
        String replacement = renames.get(names[i]);
        if (replacement == null) continue;
        if (out == null) out = new StringBuilder(text.length() + 16 * (names.length - i));
        out.append(text, copied, starts[i]).append(replacement);
        copied = ends[i];
      }
      if (out == null) return text;
      return out.append(text, copied, text.length()).toString();
    }
  }

  interface Visitor {
    void identifier(int start, int end);
  }

  static void scan(String text, Visitor visitor) {
    int n = text.length();
    int i = 0;
    // The last character of code before i, comments and whitespace aside: a '.' there makes the
    // next identifier a member or swizzle (v.xy, v . xy), never one that ends a comment.
    char lastCode = 0;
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
        lastCode = text.charAt(i - 1);
      } else if (Character.isLetter(c) || c == '_') {
        int start = i;
        while (i < n && (Character.isLetterOrDigit(text.charAt(i)) || text.charAt(i) == '_')) i++;
        if (lastCode != '.') visitor.identifier(start, i);
        lastCode = text.charAt(i - 1);
      } else {
        if (!Character.isWhitespace(c)) lastCode = c;
        i++;
      }
    }
  }
}
