package org.shadeweaver.tree;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.tree.TreeLexer.Kind;
import org.shadeweaver.tree.TreeLexer.Token;

/**
 * Parses a tree file. Statements, one per line ({@code feature} braces may span lines):
 *
 * <pre>
 * shader "Name"
 * node ID = Atom            (or a quoted atom name: node sum = "+")
 * a -> b -> c               (an end may pin a port: fresnel.fresnelRatio -> invert.x)
 * feature "Name" { id id }
 * output ID
 * </pre>
 *
 * A bad statement is reported and skipped to the end of its line, so every error shows at once.
 */
public final class TreeParser {
  private final Diagnostics diagnostics;
  private List<Token> tokens;
  private int next;

  public TreeParser(Diagnostics diagnostics) {
    this.diagnostics = diagnostics;
  }

  /** The parsed tree (possibly partial: check diagnostics for errors). */
  public ShadeTree parse(SourceFile file) {
    diagnostics.register(file);
    tokens = TreeLexer.lex(file, diagnostics);
    next = 0;
    String name = null;
    Position namePosition = null;
    Endpoint output = null;
    List<TreeNode> nodes = new ArrayList<>();
    Map<String, TreeNode> byId = new HashMap<>();
    List<Arrow> arrows = new ArrayList<>();
    List<Feature> features = new ArrayList<>();
    boolean any = false;
    while (peek().kind() != Kind.EOF) {
      Token first = peek();
      if (first.kind() == Kind.NEWLINE) {
        next++;
        continue;
      }
      any = true;
      try {
        if (isKeyword(first, "shader")) {
          next++;
          String text = expect(Kind.STRING, "a quoted shader name").text();
          if (name != null) {
            diagnostics.error(DiagnosticCode.TREE_DUPLICATE_STATEMENT, first.position(),
                "the shader is already named at " + namePosition);
          }
          name = text;
          namePosition = first.position();
        } else if (isKeyword(first, "node")) {
          next++;
          Token id = expect(Kind.IDENT, "a node id");
          expect(Kind.EQUALS, "'='");
          Token atom = peek();
          if (atom.kind() != Kind.IDENT && atom.kind() != Kind.STRING) {
            throw new Syntax(atom, "an atom name (quote names such as \"+\" or \"1-x\")");
          }
          next++;
          TreeNode node = new TreeNode(id.text(), atom.text(), id.position());
          TreeNode before = byId.putIfAbsent(node.id(), node);
          if (before != null) {
            diagnostics.error(DiagnosticCode.TREE_DUPLICATE_NODE, id.position(), "node '"
                + node.id() + "' is already declared at " + before.position());
          } else {
            nodes.add(node);
          }
        } else if (isKeyword(first, "feature")) {
          next++;
          Token featureName = expect(Kind.STRING, "a quoted feature name");
          skipNewlines();
          expect(Kind.LBRACE, "'{'");
          List<Endpoint> members = new ArrayList<>();
          while (true) {
            skipNewlines();
            Token t = peek();
            if (t.kind() == Kind.RBRACE) {
              next++;
              break;
            }
            if (t.kind() == Kind.EOF) throw new Syntax(t, "'}' to close feature '" + featureName.text() + "'");
            Token id = expect(Kind.IDENT, "a node id or '}'");
            members.add(new Endpoint(id.text(), null, id.position()));
          }
          features.add(new Feature(featureName.text(), members, first.position()));
        } else if (isKeyword(first, "output")) {
          next++;
          Token id = expect(Kind.IDENT, "a node id");
          if (output != null) {
            diagnostics.error(DiagnosticCode.TREE_DUPLICATE_STATEMENT, first.position(),
                "the output is already named at " + output.position());
          }
          output = new Endpoint(id.text(), null, id.position());
        } else if (first.kind() == Kind.IDENT) {
          parseChain(arrows);
        } else {
          throw new Syntax(first, "a statement (shader, node, feature, output or an arrow chain)");
        }
        endOfStatement();
      } catch (Syntax e) {
        if (e.token.kind() != Kind.BAD || !diagnosticAlreadyThere(e.token)) {
          diagnostics.error(DiagnosticCode.TREE_SYNTAX, e.token.position(), "expected " + e.expected
              + ", found " + describe(e.token));
        }
        while (peek().kind() != Kind.NEWLINE && peek().kind() != Kind.EOF) next++;
      }
    }
    if (!any) {
      diagnostics.error(DiagnosticCode.TREE_EMPTY, file.at(1, 1), file.text().isBlank()
          ? "empty tree file" : "tree file has no statements");
    }
    return new ShadeTree(name == null ? baseName(file.path()) : name, file.path(), nodes, arrows,
        features, output);
  }

  private boolean diagnosticAlreadyThere(Token bad) {
    return bad.text().startsWith("\"");
  }

  private void parseChain(List<Arrow> arrows) {
    List<Endpoint> chain = new ArrayList<>();
    chain.add(endpoint());
    while (peek().kind() == Kind.ARROW) {
      next++;
      chain.add(endpoint());
    }
    if (chain.size() < 2) throw new Syntax(peek(), "'->'");
    for (int i = 1; i + 1 < chain.size(); i++) {
      if (chain.get(i).port() != null) {
        diagnostics.error(DiagnosticCode.TREE_SYNTAX, chain.get(i).position(), "a port can only be"
            + " pinned at the ends of an arrow; split the chain to pin '" + chain.get(i) + "'");
      }
    }
    for (int i = 0; i + 1 < chain.size(); i++) arrows.add(new Arrow(chain.get(i), chain.get(i + 1)));
  }

  private Endpoint endpoint() {
    Token id = expect(Kind.IDENT, "a node id");
    if (peek().kind() == Kind.DOT) {
      next++;
      Token port = expect(Kind.IDENT, "a port name after '.'");
      return new Endpoint(id.text(), port.text(), id.position());
    }
    return new Endpoint(id.text(), null, id.position());
  }

  private void endOfStatement() {
    Token t = peek();
    if (t.kind() != Kind.NEWLINE && t.kind() != Kind.EOF) throw new Syntax(t, "end of line");
  }

  private void skipNewlines() {
    while (peek().kind() == Kind.NEWLINE) next++;
  }

  private Token expect(Kind kind, String what) {
    Token t = peek();
    if (t.kind() != kind) throw new Syntax(t, what);
    next++;
    return t;
  }

  private Token peek() {
    return tokens.get(next);
  }

  private Token peek(int ahead) {
    return tokens.get(Math.min(next + ahead, tokens.size() - 1));
  }

  /** A statement keyword, unless it starts an arrow chain from a node that has its name. */
  private boolean isKeyword(Token t, String word) {
    Kind after = peek(1).kind();
    return t.kind() == Kind.IDENT && t.text().equals(word) && after != Kind.ARROW && after != Kind.DOT;
  }

  private static String describe(Token t) {
    return switch (t.kind()) {
      case NEWLINE -> "end of line";
      case EOF -> "end of file";
      case STRING -> "string \"" + t.text() + "\"";
      default -> "'" + t.text() + "'";
    };
  }

  private static String baseName(String path) {
    String file = path.substring(path.lastIndexOf('/') + 1);
    int dot = file.lastIndexOf('.');
    return dot > 0 ? file.substring(0, dot) : file;
  }

  /** Unwinds a malformed statement to the parser loop, which reports and skips the line. */
  private static final class Syntax extends RuntimeException {
    private static final long serialVersionUID = 1L;
    final transient Token token;
    final String expected;

    Syntax(Token token, String expected) {
      super(null, null, false, false);
      this.token = token;
      this.expected = expected;
    }
  }
}
