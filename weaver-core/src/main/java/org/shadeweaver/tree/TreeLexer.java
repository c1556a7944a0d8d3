package org.shadeweaver.tree;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.List;
import org.shadeweaver.source.CommentText;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.SourceFile;

/**
 * Splits a tree file into tokens; {@code #} starts a comment, newlines end statements. Lines are
 * lexed as the parser reaches them, so memory holds one line's tokens, whatever the file's size. A
 * string ends on its line and holds no control character: its text is written into comments of the
 * woven shader, where a line break would end the comment.
 */
final class TreeLexer {
  enum Kind {
    IDENT,
    STRING,
    ARROW,
    DOT,
    LBRACE,
    RBRACE,
    EQUALS,
    LPAREN,
    RPAREN,
    COMMA,
    NUMBER,
    NEWLINE,
    EOF,
    BAD
  }

  record Token(Kind kind, String text, Position position) {}

  private final SourceFile file;
  private final Diagnostics diagnostics;
  private final List<String> lines;
  private final Deque<Token> pending = new ArrayDeque<>();
  private int lineNumber;

  TreeLexer(SourceFile file, Diagnostics diagnostics) {
    this.file = file;
    this.diagnostics = diagnostics;
    this.lines = file.lines();
  }

  /** The token {@code ahead} places from the next one (0 or 1); EOF for ever at the end. */
  Token peek(int ahead) {
    while (pending.size() <= ahead) {
      if (lineNumber >= lines.size()) {
        if (pending.isEmpty() || pending.peekLast().kind() != Kind.EOF) {
          pending.add(new Token(Kind.EOF, "", file.at(Math.max(1, lines.size()), 1)));
        }
        if (pending.size() <= ahead) return pending.peekLast();
      } else {
        lexLine(++lineNumber);
      }
    }
    if (ahead == 0) return pending.peekFirst();
    java.util.Iterator<Token> it = pending.iterator();
    for (int k = 0; k < ahead; k++) it.next();
    return it.next();
  }

  /** Consumes the next token. */
  void advance() {
    peek(0);
    if (pending.peekFirst().kind() != Kind.EOF) pending.removeFirst();
  }

  private void lexLine(int n) {
    String line = lines.get(n - 1);
    int i = 0;
    while (i < line.length()) {
      char c = line.charAt(i);
      if (c == '#') break;
      if (Character.isWhitespace(c)) {
        i++;
        continue;
      }
      // Made only where a token starts, not for every blank: large trees have millions of them.
      Position at = file.at(n, i + 1);
      if (Character.isLetter(c) || c == '_') {
        int start = i;
        while (i < line.length()
            && (Character.isLetterOrDigit(line.charAt(i)) || line.charAt(i) == '_')) i++;
        pending.add(new Token(Kind.IDENT, line.substring(start, i), at));
      } else if (c == '"') {
        int end = string(line, i, n, at);
        if (end < 0) break;
        i = end;
      } else if (c == '-' && i + 1 < line.length() && line.charAt(i + 1) == '>') {
        pending.add(new Token(Kind.ARROW, "->", at));
        i += 2;
      } else if (Character.isDigit(c)
          || (c == '-' || c == '+' || c == '.')
              && i + 1 < line.length()
              && (Character.isDigit(line.charAt(i + 1)) || line.charAt(i + 1) == '.')) {
        // A number of a node's constant binding: 1, -0.5, 2.5e-3 (checked by the parser).
        int start = i++;
        while (i < line.length()
            && (Character.isLetterOrDigit(line.charAt(i))
                || line.charAt(i) == '.'
                || (line.charAt(i) == '-' || line.charAt(i) == '+')
                    && (line.charAt(i - 1) == 'e' || line.charAt(i - 1) == 'E'))) i++;
        pending.add(new Token(Kind.NUMBER, line.substring(start, i), at));
      } else if (c == '.' || c == '{' || c == '}' || c == '=' || c == '(' || c == ')' || c == ',') {
        Kind kind =
            switch (c) {
              case '.' -> Kind.DOT;
              case '{' -> Kind.LBRACE;
              case '}' -> Kind.RBRACE;
              case '(' -> Kind.LPAREN;
              case ')' -> Kind.RPAREN;
              case ',' -> Kind.COMMA;
              default -> Kind.EQUALS;
            };
        pending.add(new Token(kind, String.valueOf(c), at));
        i++;
      } else {
        int start = i;
        while (i < line.length() && !Character.isWhitespace(line.charAt(i))) i++;
        pending.add(new Token(Kind.BAD, line.substring(start, i), at));
      }
    }
    pending.add(new Token(Kind.NEWLINE, "\n", file.at(n, line.length() + 1)));
  }

  /**
   * Lexes the string opening at {@code i}; returns the index after it, or -1 when it is not closed
   * on the line (reported; the rest of the line is one bad token). A string holding a control
   * character is reported at that character and becomes a bad token, which the parser does not
   * report again.
   */
  private int string(String line, int i, int n, Position at) {
    // Most strings (atom names) hold no escape and no control character: take them as they are.
    for (int j = i + 1; j < line.length(); j++) {
      char d = line.charAt(j);
      if (d == '"') {
        pending.add(new Token(Kind.STRING, line.substring(i + 1, j), at));
        return j + 1;
      }
      if (d == '\\' || CommentText.breaksComment(d)) break;
    }
    StringBuilder text = new StringBuilder();
    int j = i + 1;
    int control = -1;
    while (j < line.length()) {
      char d = line.charAt(j);
      if (CommentText.breaksComment(d) && control < 0) control = j;
      if (d == '\\' && j + 1 < line.length()) {
        if (CommentText.breaksComment(line.charAt(j + 1)) && control < 0) control = j + 1;
        text.append(line.charAt(j + 1));
        j += 2;
      } else if (d == '"') {
        if (control >= 0) {
          diagnostics.error(
              DiagnosticCode.TREE_UNSAFE_TEXT,
              file.at(n, control + 1),
              String.format(
                  "a string cannot hold the control character U+%04X: its text is written into comments"
                      + " of the woven shader",
                  (int) line.charAt(control)));
          pending.add(new Token(Kind.BAD, line.substring(i, j + 1), at));
        } else {
          pending.add(new Token(Kind.STRING, text.toString(), at));
        }
        return j + 1;
      } else {
        text.append(d);
        j++;
      }
    }
    diagnostics.error(
        DiagnosticCode.TREE_UNTERMINATED_STRING,
        at,
        "unterminated string: a string ends with '\"' on the same line");
    pending.add(new Token(Kind.BAD, line.substring(i), at));
    return -1;
  }
}
