package org.shadeweaver.atoms;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.List;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.SourceLine;

/**
 * Whether a body is self-contained: the weaver writes it between lines of its own (inside {@code {
 * }}, in {@code main}, or at global scope for a routine), so a body that closes a brace it did not
 * open, leaves one open, leaves a {@code /*} comment or an {@code #if} open, or ends in a line
 * continuation would break the weaver's lines instead of its own, and glslang's error would land on
 * a line the user never wrote. Checked when the atom loads, at the offending character.
 */
final class BodyShape {
  private BodyShape() {}

  /** What is wrong, where. */
  record Problem(Position position, String message) {}

  /**
   * The first way {@code lines} (a body, with its file positions) is not self-contained, or null.
   */
  static Problem check(List<SourceLine> lines) {
    Deque<Position> braces = new ArrayDeque<>();
    Deque<Position> conditionals = new ArrayDeque<>();
    Position comment = null;
    for (SourceLine line : lines) {
      String text = line.text();
      Position start = line.position();
      String directive = comment == null ? text.strip() : "";
      if (directive.startsWith("#")) {
        String word = directive.substring(1).strip().split("[\\s(]", 2)[0];
        Position at = at(start, text.indexOf('#'));
        switch (word) {
          case "if", "ifdef", "ifndef" -> conditionals.push(at);
          case "endif" -> {
            if (conditionals.isEmpty())
              return new Problem(at, "'#endif' without an '#if' in this body");
            conditionals.pop();
          }
          case "else", "elif" -> {
            if (conditionals.isEmpty())
              return new Problem(at, "'#" + word + "' without an '#if' in this body");
          }
          default -> {}
        }
        continue;
      }
      for (int i = 0; i < text.length(); i++) {
        char c = text.charAt(i);
        if (comment != null) {
          if (c == '*' && i + 1 < text.length() && text.charAt(i + 1) == '/') {
            comment = null;
            i++;
          }
          continue;
        }
        if (c == '/' && i + 1 < text.length() && text.charAt(i + 1) == '/') break;
        if (c == '/' && i + 1 < text.length() && text.charAt(i + 1) == '*') {
          comment = at(start, i);
          i++;
        } else if (c == '{') {
          braces.push(at(start, i));
        } else if (c == '}') {
          if (braces.isEmpty()) {
            return new Problem(
                at(start, i), "'}' closes a brace this body did not open (the weaver's own)");
          }
          braces.pop();
        }
      }
    }
    if (comment != null) return new Problem(comment, "'/*' comment never closed in this body");
    if (!braces.isEmpty()) return new Problem(braces.peek(), "'{' never closed in this body");
    if (!conditionals.isEmpty()) {
      return new Problem(conditionals.peek(), "'#if' without its '#endif' in this body");
    }
    if (!lines.isEmpty()) {
      SourceLine last = lines.get(lines.size() - 1);
      if (last.text().endsWith("\\")) {
        return new Problem(
            at(last.position(), last.text().length() - 1),
            "the body's last line ends in '\\', which would continue it onto the weaver's line");
      }
    }
    return null;
  }

  private static Position at(Position line, int index) {
    return new Position(line.path(), line.line(), index + 1);
  }
}
