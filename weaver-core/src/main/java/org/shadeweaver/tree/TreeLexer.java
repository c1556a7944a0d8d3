package org.shadeweaver.tree;

import java.util.ArrayList;
import java.util.List;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.SourceFile;

/** Splits a tree file into tokens; {@code #} starts a comment, newlines end statements. */
final class TreeLexer {
  enum Kind { IDENT, STRING, ARROW, DOT, LBRACE, RBRACE, EQUALS, NEWLINE, EOF, BAD }

  record Token(Kind kind, String text, Position position) {}

  static List<Token> lex(SourceFile file, Diagnostics diagnostics) {
    List<Token> tokens = new ArrayList<>();
    List<String> lines = file.lines();
    for (int n = 1; n <= lines.size(); n++) {
      String line = lines.get(n - 1);
      int i = 0;
      while (i < line.length()) {
        char c = line.charAt(i);
        Position at = file.at(n, i + 1);
        if (c == '#') break;
        if (Character.isWhitespace(c)) {
          i++;
        } else if (Character.isLetter(c) || c == '_') {
          int start = i;
          while (i < line.length() && (Character.isLetterOrDigit(line.charAt(i)) || line.charAt(i) == '_')) i++;
          tokens.add(new Token(Kind.IDENT, line.substring(start, i), at));
        } else if (c == '"') {
          StringBuilder text = new StringBuilder();
          int j = i + 1;
          boolean closed = false;
          while (j < line.length()) {
            char d = line.charAt(j);
            if (d == '\\' && j + 1 < line.length()) {
              text.append(line.charAt(j + 1));
              j += 2;
            } else if (d == '"') {
              closed = true;
              j++;
              break;
            } else {
              text.append(d);
              j++;
            }
          }
          if (!closed) {
            diagnostics.error(DiagnosticCode.TREE_UNTERMINATED_STRING, at,
                "unterminated string: a string ends with '\"' on the same line");
            tokens.add(new Token(Kind.BAD, line.substring(i), at));
            break;
          }
          tokens.add(new Token(Kind.STRING, text.toString(), at));
          i = j;
        } else if (c == '-' && i + 1 < line.length() && line.charAt(i + 1) == '>') {
          tokens.add(new Token(Kind.ARROW, "->", at));
          i += 2;
        } else if (c == '.') {
          tokens.add(new Token(Kind.DOT, ".", at));
          i++;
        } else if (c == '{') {
          tokens.add(new Token(Kind.LBRACE, "{", at));
          i++;
        } else if (c == '}') {
          tokens.add(new Token(Kind.RBRACE, "}", at));
          i++;
        } else if (c == '=') {
          tokens.add(new Token(Kind.EQUALS, "=", at));
          i++;
        } else {
          int start = i;
          while (i < line.length() && !Character.isWhitespace(line.charAt(i))) i++;
          tokens.add(new Token(Kind.BAD, line.substring(start, i), at));
        }
      }
      tokens.add(new Token(Kind.NEWLINE, "\n", file.at(n, line.length() + 1)));
    }
    tokens.add(new Token(Kind.EOF, "", file.at(Math.max(1, lines.size()), 1)));
    return tokens;
  }

  private TreeLexer() {}
}
