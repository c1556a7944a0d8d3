package org.shadeweaver.host;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Finds the parts of an atom body the host can compute once per model (space-free paper, section
 * 2.3 and 3.1: "any computations which do not vary per-vertex or per-pixel are moved to the CPU"):
 * the largest sub-expressions, on the right of an assignment, built only from model-frequency
 * values (uniforms, constants) by arithmetic and pure built-in functions, such as {@code albedo *
 * lightColor} in {@code diffuse = albedo * lightColor * max(dot(n, l), 0.0)}. Conservative by
 * construction: a statement it cannot parse is left alone, as is any name the body may write (on
 * the left of an assignment, next to {@code ++} or {@code --}, or passed to a function that is not
 * a built-in, which may take it as {@code out}), and a part that spans lines (so the woven line map
 * still holds). Nothing is reassociated: {@code max(..) * albedo * lightColor} has no such part.
 */
public final class BodyHoister {
  private BodyHoister() {}

  /**
   * One host-computable part of a body.
   *
   * @param start offset of its first character in the body
   * @param end offset past its last character
   * @param node the parsed part
   * @param glslType its GLSL type
   */
  public record Part(int start, int end, HostExpression.Node node, String glslType) {}

  private static final Pattern CALL = Pattern.compile("\\b([A-Za-z_][A-Za-z0-9_]*)\\s*\\(");
  private static final Pattern WORD = Pattern.compile("\\b[A-Za-z_][A-Za-z0-9_]*\\b");
  private static final Set<String> NOT_CALLS = Set.of("if", "for", "while", "switch", "return");

  /**
   * The host-computable parts of {@code body}, in order, none inside another.
   *
   * @param body an atom body, with the node's own names
   * @param model the body's names of model-frequency values, each with its GLSL type ({@code float}
   *     or {@code vecN})
   * @return the parts, by offset
   */
  public static List<Part> parts(String body, Map<String, String> model) {
    if (model.isEmpty() || body.indexOf('#') >= 0) return List.of();
    String code = withoutComments(body);
    Set<String> readOnly = new HashSet<>(model.keySet());
    readOnly.removeAll(written(code));
    if (readOnly.isEmpty()) return List.of();
    List<Part> out = new ArrayList<>();
    for (int[] rhs : rightHandSides(code)) {
      HostExpression e = HostExpression.parse(code, rhs[0], rhs[1]);
      if (e != null) collect(e.root(), code, readOnly, model, out);
    }
    return out;
  }

  private static void collect(
      HostExpression.Node node,
      String code,
      Set<String> readOnly,
      Map<String, String> model,
      List<Part> out) {
    if (HostExpression.hostComputable(node, readOnly)) {
      String type = HostExpression.type(node, model::get);
      boolean oneLine = code.substring(node.start(), node.end()).indexOf('\n') < 0;
      if (type != null
          && oneLine
          && HostExpression.computes(node)
          && !HostExpression.names(node).isEmpty()) {
        out.add(new Part(node.start(), node.end(), node, type));
      }
      return;
    }
    for (HostExpression.Node child : HostExpression.children(node)) {
      collect(child, code, readOnly, model, out);
    }
  }

  /**
   * The right-hand sides of the body's assignments at statement level: for each statement (split at
   * {@code ;}, <code>{</code> and <code>}</code> outside parentheses) with an assignment operator
   * outside parentheses, the offsets after it and at the statement's end.
   */
  private static List<int[]> rightHandSides(String code) {
    List<int[]> out = new ArrayList<>();
    int depth = 0;
    int start = 0;
    int assign = -1;
    for (int i = 0; i < code.length(); i++) {
      char c = code.charAt(i);
      if (c == '(' || c == '[') depth++;
      else if (c == ')' || c == ']') depth--;
      else if (depth == 0 && (c == ';' || c == '{' || c == '}')) {
        if (assign >= 0) out.add(new int[] {assign, i});
        start = i + 1;
        assign = -1;
      } else if (depth == 0 && c == '=' && assign < 0 && isAssignment(code, i, start)) {
        assign = i + 1;
      }
    }
    return out;
  }

  /** True for {@code =} or a compound assignment's {@code =}, not {@code ==, <=, >=, !=}. */
  private static boolean isAssignment(String code, int i, int statementStart) {
    char next = i + 1 < code.length() ? code.charAt(i + 1) : ' ';
    char prev = i > statementStart ? code.charAt(i - 1) : ' ';
    if (next == '=' || prev == '=' || prev == '!') return false;
    // <= and >= compare; <<= and >>= assign, but are never host-computable (integers).
    return prev != '<' && prev != '>';
  }

  /** Every name the body may write: assigned, incremented, or passed to a function not built in. */
  private static Set<String> written(String code) {
    Set<String> out = new HashSet<>();
    int depth = 0;
    int start = 0;
    for (int i = 0; i < code.length(); i++) {
      char c = code.charAt(i);
      if (c == '(' || c == '[') depth++;
      else if (c == ')' || c == ']') depth--;
      else if (c == ';' || c == '{' || c == '}') start = i + 1;
      else if (c == '=' && isAssignment(code, i, start)) {
        // Whatever stands left of an assignment, back to the statement's start or an open
        // parenthesis (a for loop's initializer), may be written.
        int from = i - 1;
        int level = 0;
        while (from >= start) {
          char p = code.charAt(from);
          if (p == ')' || p == ']') level++;
          else if (p == '(' || p == '[') {
            if (level == 0) break;
            level--;
          }
          from--;
        }
        words(code.substring(from + 1, i), out);
      }
      if (i + 1 < code.length()
          && (c == '+' && code.charAt(i + 1) == '+' || c == '-' && code.charAt(i + 1) == '-')) {
        words(code.substring(Math.max(0, i - 64), Math.min(code.length(), i + 66)), out);
      }
    }
    Matcher m = CALL.matcher(code);
    while (m.find()) {
      String f = m.group(1);
      if (NOT_CALLS.contains(f) || HostExpression.isKnownFunction(f)) continue;
      int close = closing(code, m.end() - 1);
      words(code.substring(m.end(), close), out);
    }
    return out;
  }

  private static int closing(String code, int open) {
    int depth = 0;
    for (int i = open; i < code.length(); i++) {
      if (code.charAt(i) == '(') depth++;
      else if (code.charAt(i) == ')' && --depth == 0) return i;
    }
    return code.length();
  }

  private static void words(String text, Set<String> out) {
    Matcher m = WORD.matcher(text);
    while (m.find()) out.add(m.group());
  }

  /** The body with each comment's characters (but not its line breaks) blanked, offsets kept. */
  static String withoutComments(String body) {
    StringBuilder out = new StringBuilder(body);
    int i = 0;
    while (i < body.length()) {
      if (body.startsWith("//", i)) {
        while (i < body.length() && body.charAt(i) != '\n') out.setCharAt(i++, ' ');
      } else if (body.startsWith("/*", i)) {
        int close = body.indexOf("*/", i + 2);
        int end = close < 0 ? body.length() : close + 2;
        for (; i < end; i++) if (body.charAt(i) != '\n') out.setCharAt(i, ' ');
      } else {
        i++;
      }
    }
    return out.toString();
  }
}
