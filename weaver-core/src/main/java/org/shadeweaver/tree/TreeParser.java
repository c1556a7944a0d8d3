package org.shadeweaver.tree;

import java.nio.file.Files;
import java.nio.file.Path;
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
 * import "effect.tree" as p (its nodes and features, ids prefixed: p.normals, p.normals.port)
 * merge a b                 (one node of the same atom; arrows and features are the union)
 * </pre>
 *
 * A bad statement is reported and skipped to the end of its line, so every error shows at once.
 * Imports resolve relative to the importing file; an imported file's shader and output
 * statements are ignored.
 */
public final class TreeParser {
  private final Diagnostics diagnostics;
  private final List<Path> importing = new ArrayList<>();
  private List<Token> tokens;
  private int next;

  public TreeParser(Diagnostics diagnostics) {
    this.diagnostics = diagnostics;
  }

  /** An endpoint as written: dotted names, resolved once every node (imports too) is known. */
  private record Written(List<String> names, Position position) {}

  /** What the statements of one file have declared so far. */
  private static final class Declared {
    String name;
    Position namePosition;
    Written output;
    final List<TreeNode> nodes = new ArrayList<>();
    final Map<String, TreeNode> byId = new HashMap<>();
    final List<List<Written>> chains = new ArrayList<>();
    final List<Arrow> importedArrows = new ArrayList<>();
    final List<Feature> importedFeatures = new ArrayList<>();
    final List<String> featureNames = new ArrayList<>();
    final List<Position> featurePositions = new ArrayList<>();
    final List<List<Written>> featureMembers = new ArrayList<>();
    final List<List<Written>> merges = new ArrayList<>();
    final Map<String, Position> prefixes = new HashMap<>();
  }

  /** The parsed tree (possibly partial: check diagnostics for errors). */
  public ShadeTree parse(SourceFile file) {
    Path self = Path.of(file.path()).toAbsolutePath().normalize();
    importing.add(self);
    try {
      return parseFile(file);
    } finally {
      importing.remove(importing.size() - 1);
    }
  }

  private ShadeTree parseFile(SourceFile file) {
    diagnostics.register(file);
    List<Token> saved = tokens;
    int savedNext = next;
    tokens = TreeLexer.lex(file, diagnostics);
    next = 0;
    Declared d = new Declared();
    boolean any = false;
    while (peek().kind() != Kind.EOF) {
      if (peek().kind() == Kind.NEWLINE) {
        next++;
        continue;
      }
      any = true;
      try {
        statement(file, d);
        endOfStatement();
      } catch (Syntax e) {
        if (e.token.kind() != Kind.BAD || !diagnosticAlreadyThere(e.token)) {
          diagnostics.error(DiagnosticCode.TREE_SYNTAX, e.token.position(), "expected " + e.expected
              + ", found " + describe(e.token));
        }
        while (peek().kind() != Kind.NEWLINE && peek().kind() != Kind.EOF) next++;
      }
    }
    tokens = saved;
    next = savedNext;
    if (!any) {
      diagnostics.error(DiagnosticCode.TREE_EMPTY, file.at(1, 1), file.text().isBlank()
          ? "empty tree file" : "tree file has no statements");
    }
    return resolve(file, d);
  }

  private void statement(SourceFile file, Declared d) {
    Token first = peek();
    if (isKeyword(first, "shader")) {
      next++;
      String text = expect(Kind.STRING, "a quoted shader name").text();
      if (d.name != null) {
        diagnostics.error(DiagnosticCode.TREE_DUPLICATE_STATEMENT, first.position(),
            "the shader is already named at " + d.namePosition);
      }
      d.name = text;
      d.namePosition = first.position();
    } else if (isKeyword(first, "node")) {
      next++;
      Token id = expect(Kind.IDENT, "a node id");
      expect(Kind.EQUALS, "'='");
      Token atom = peek();
      if (atom.kind() != Kind.IDENT && atom.kind() != Kind.STRING) {
        throw new Syntax(atom, "an atom name (quote names such as \"+\" or \"1-x\")");
      }
      next++;
      declare(d, new TreeNode(id.text(), atom.text(), id.position()));
    } else if (isKeyword(first, "feature")) {
      next++;
      Token featureName = expect(Kind.STRING, "a quoted feature name");
      skipNewlines();
      expect(Kind.LBRACE, "'{'");
      List<Written> members = new ArrayList<>();
      while (true) {
        skipNewlines();
        Token t = peek();
        if (t.kind() == Kind.RBRACE) {
          next++;
          break;
        }
        if (t.kind() == Kind.EOF) throw new Syntax(t, "'}' to close feature '" + featureName.text() + "'");
        members.add(written("a node id or '}'"));
      }
      d.featureNames.add(featureName.text());
      d.featurePositions.add(first.position());
      d.featureMembers.add(members);
    } else if (isKeyword(first, "output")) {
      next++;
      Written id = written("a node id");
      if (d.output != null) {
        diagnostics.error(DiagnosticCode.TREE_DUPLICATE_STATEMENT, first.position(),
            "the output is already named at " + d.output.position());
      }
      d.output = id;
    } else if (isKeyword(first, "import")) {
      next++;
      Token path = expect(Kind.STRING, "a quoted file name");
      Token as = expect(Kind.IDENT, "'as'");
      if (!as.text().equals("as")) throw new Syntax(as, "'as'");
      Token prefix = expect(Kind.IDENT, "a prefix for the imported node ids");
      endOfStatement();
      importTree(file, d, path, prefix);
    } else if (isKeyword(first, "merge")) {
      next++;
      List<Written> merged = new ArrayList<>();
      merged.add(written("a node id"));
      while (peek().kind() == Kind.IDENT) merged.add(written("a node id"));
      if (merged.size() < 2) throw new Syntax(peek(), "a second node id to merge");
      d.merges.add(merged);
    } else if (first.kind() == Kind.IDENT) {
      List<Written> chain = new ArrayList<>();
      chain.add(written("a node id"));
      while (peek().kind() == Kind.ARROW) {
        next++;
        chain.add(written("a node id"));
      }
      if (chain.size() < 2) throw new Syntax(peek(), "'->'");
      d.chains.add(chain);
    } else {
      throw new Syntax(first, "a statement (shader, node, feature, output, import, merge or an arrow chain)");
    }
  }

  private void declare(Declared d, TreeNode node) {
    TreeNode before = d.byId.putIfAbsent(node.id(), node);
    if (before != null) {
      diagnostics.error(DiagnosticCode.TREE_DUPLICATE_NODE, node.position(), "node '" + node.id()
          + "' is already declared at " + before.position());
    } else {
      d.nodes.add(node);
    }
  }

  private void importTree(SourceFile file, Declared d, Token pathToken, Token prefix) {
    Position at = pathToken.position();
    Position known = d.prefixes.putIfAbsent(prefix.text(), prefix.position());
    if (known != null) {
      diagnostics.error(DiagnosticCode.TREE_DUPLICATE_STATEMENT, prefix.position(), "prefix '"
          + prefix.text() + "' is already used by the import at " + known);
      return;
    }
    Path base = Path.of(file.path()).getParent();
    Path target = base == null ? Path.of(pathToken.text()) : base.resolve(pathToken.text());
    Path absolute = target.toAbsolutePath().normalize();
    int loop = importing.indexOf(absolute);
    if (loop >= 0) {
      List<String> chain = new ArrayList<>();
      for (Path p : importing.subList(loop, importing.size())) chain.add(p.getFileName().toString());
      chain.add(absolute.getFileName().toString());
      diagnostics.error(DiagnosticCode.TREE_IMPORT_CYCLE, at, "import cycle: " + String.join(" -> ", chain));
      return;
    }
    if (!Files.isRegularFile(target)) {
      diagnostics.error(DiagnosticCode.TREE_IMPORT_MISSING, at, "cannot import '" + pathToken.text()
          + "': no such file (" + target + ")");
      return;
    }
    SourceFile imported = SourceFile.read(target, diagnostics);
    if (imported == null) return;
    importing.add(absolute);
    ShadeTree tree;
    try {
      tree = parseFile(imported);
    } finally {
      importing.remove(importing.size() - 1);
    }
    String p = prefix.text() + ".";
    for (TreeNode n : tree.nodes()) declare(d, new TreeNode(p + n.id(), n.atom(), n.position()));
    for (Arrow a : tree.arrows()) d.importedArrows.add(new Arrow(prefixed(p, a.from()), prefixed(p, a.to())));
    for (Feature f : tree.features()) {
      List<Endpoint> members = new ArrayList<>();
      for (Endpoint e : f.nodes()) members.add(prefixed(p, e));
      d.importedFeatures.add(new Feature(f.name(), members, f.position()));
    }
  }

  private static Endpoint prefixed(String prefix, Endpoint e) {
    return new Endpoint(prefix + e.node(), e.port(), e.position());
  }

  /**
   * Resolves dotted names now that every node is known (the longest prefix that names a node is
   * the node, one more name is its port), then applies the merges.
   */
  private ShadeTree resolve(SourceFile file, Declared d) {
    List<Arrow> arrows = new ArrayList<>(d.importedArrows);
    for (List<Written> written : d.chains) {
      List<Endpoint> chain = new ArrayList<>();
      for (Written w : written) chain.add(endpoint(w, d));
      checkChainPins(chain, d);
      for (int i = 0; i + 1 < chain.size(); i++) arrows.add(new Arrow(chain.get(i), chain.get(i + 1)));
    }
    List<Feature> features = new ArrayList<>(d.importedFeatures);
    for (int i = 0; i < d.featureNames.size(); i++) {
      List<Endpoint> members = new ArrayList<>();
      for (Written w : d.featureMembers.get(i)) members.add(nodeOnly(w, d));
      features.add(new Feature(d.featureNames.get(i), members, d.featurePositions.get(i)));
    }
    Endpoint output = d.output == null ? null : nodeOnly(d.output, d);
    ShadeTree tree = new ShadeTree(d.name == null ? baseName(file.path()) : d.name, file.path(),
        d.nodes, arrows, features, output);
    for (List<Written> m : d.merges) tree = merge(tree, m, d);
    return tree;
  }

  private void checkChainPins(List<Endpoint> chain, Declared d) {
    for (int i = 1; i + 1 < chain.size(); i++) {
      if (chain.get(i).port() != null && d.byId.containsKey(chain.get(i).node())) {
        diagnostics.error(DiagnosticCode.TREE_SYNTAX, chain.get(i).position(), "a port can only be"
            + " pinned at the ends of an arrow; split the chain to pin '" + chain.get(i) + "'");
      }
    }
  }

  private static Endpoint endpoint(Written w, Declared d) {
    for (int k = w.names().size(); k >= 1; k--) {
      String id = String.join(".", w.names().subList(0, k));
      if (d.byId.containsKey(id) && w.names().size() - k <= 1) {
        return new Endpoint(id, k < w.names().size() ? w.names().get(k) : null, w.position());
      }
    }
    // Unknown: the checker reports the node; a last name stays the port.
    List<String> n = w.names();
    return n.size() == 1 ? new Endpoint(n.get(0), null, w.position())
        : new Endpoint(String.join(".", n.subList(0, n.size() - 1)), n.get(n.size() - 1), w.position());
  }

  private Endpoint nodeOnly(Written w, Declared d) {
    Endpoint e = endpoint(w, d);
    if (e.port() == null) return e;
    String whole = String.join(".", w.names());
    return new Endpoint(whole, null, w.position());
  }

  /** One node for several of the same atom: the first keeps its place, the others fold into it. */
  private ShadeTree merge(ShadeTree tree, List<Written> names, Declared d) {
    List<Endpoint> ends = new ArrayList<>();
    for (Written w : names) ends.add(nodeOnly(w, d));
    TreeNode keep = tree.node(ends.get(0).node());
    if (keep == null) {
      diagnostics.error(DiagnosticCode.TREE_UNKNOWN_NODE, ends.get(0).position(), "cannot merge unknown"
          + " node '" + ends.get(0).node() + "'");
      return tree;
    }
    java.util.Set<String> gone = new java.util.HashSet<>();
    for (Endpoint e : ends.subList(1, ends.size())) {
      TreeNode other = tree.node(e.node());
      if (other == null) {
        diagnostics.error(DiagnosticCode.TREE_UNKNOWN_NODE, e.position(), "cannot merge unknown node '"
            + e.node() + "'");
      } else if (!other.atom().equals(keep.atom())) {
        diagnostics.error(DiagnosticCode.TREE_MERGE_MISMATCH, e.position(), "cannot merge '" + e.node()
            + "' (" + other.atom() + ") into '" + keep.id() + "' (" + keep.atom() + "): only nodes of"
            + " the same atom are one node");
      } else if (other != keep) {
        gone.add(other.id());
      }
    }
    if (gone.isEmpty()) return tree;
    List<TreeNode> nodes = new ArrayList<>();
    for (TreeNode n : tree.nodes()) if (!gone.contains(n.id())) nodes.add(n);
    List<Arrow> arrows = new ArrayList<>();
    java.util.Set<String> seen = new java.util.HashSet<>();
    for (Arrow a : tree.arrows()) {
      Arrow r = new Arrow(renamed(a.from(), gone, keep.id()), renamed(a.to(), gone, keep.id()));
      if (seen.add(r.from() + "->" + r.to())) arrows.add(r);
    }
    List<Feature> features = new ArrayList<>();
    for (Feature f : tree.features()) {
      List<Endpoint> members = new ArrayList<>();
      java.util.Set<String> in = new java.util.HashSet<>();
      for (Endpoint e : f.nodes()) {
        Endpoint r = renamed(e, gone, keep.id());
        if (in.add(r.node())) members.add(r);
      }
      features.add(new Feature(f.name(), members, f.position()));
    }
    Endpoint output = tree.output() == null ? null : renamed(tree.output(), gone, keep.id());
    for (String g : gone) d.byId.remove(g);
    return new ShadeTree(tree.name(), tree.path(), nodes, arrows, features, output);
  }

  private static Endpoint renamed(Endpoint e, java.util.Set<String> gone, String keep) {
    return gone.contains(e.node()) ? new Endpoint(keep, e.port(), e.position()) : e;
  }

  /** A node id, possibly dotted (an imported node, a port): {@code a}, {@code p.a}, {@code p.a.x}. */
  private Written written(String what) {
    Token id = expect(Kind.IDENT, what);
    List<String> names = new ArrayList<>();
    names.add(id.text());
    while (peek().kind() == Kind.DOT) {
      next++;
      names.add(expect(Kind.IDENT, "a name after '.'").text());
    }
    return new Written(names, id.position());
  }

  private boolean diagnosticAlreadyThere(Token bad) {
    return bad.text().startsWith("\"");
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
