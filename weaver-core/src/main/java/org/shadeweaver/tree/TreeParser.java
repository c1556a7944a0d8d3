package org.shadeweaver.tree;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Limits;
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
 * node ID = Atom(g = name, g = 0.5, g = (1, 0, 0))   (the node's globals bound per node)
 * a -> b -> c               (an end may pin a port: fresnel.fresnelRatio -> invert.x)
 * feature "Name" { id id }
 * output ID
 * import "effect.tree" as p (its nodes and features, ids prefixed: p.normals, p.normals.port)
 * merge a b                 (one node of the same atom; arrows and features are the union)
 * </pre>
 *
 * A bad statement is reported and skipped to the end of its line, so every error shows at once.
 * Imports are found by an {@link ImportPolicy} (by default relative to the importing file); an
 * imported file's shader and output statements are ignored. Each imported file is read and parsed
 * once, however often it is imported, and the {@link Limits} on sizes, nesting and file counts are
 * checked before the work they bound.
 */
public final class TreeParser {
  private final Diagnostics diagnostics;
  private final ImportPolicy policy;
  private final List<Path> importing = new ArrayList<>();

  /** Every imported file parsed so far, by absolute path: its tree, ids unprefixed. */
  private final Map<Path, ShadeTree> parsed = new HashMap<>();

  private long bytesRead;

  /** Nodes, arrows, features and feature members built so far in all files of this parse. */
  private final int[] built = new int[4];

  private final boolean[] reported = new boolean[4];
  private static final int NODES = 0;
  private static final int ARROWS = 1;
  private static final int FEATURES = 2;
  private static final int MEMBERS = 3;
  private TreeLexer tokens;

  /**
   * A parser whose imports resolve relative to the importing file.
   *
   * @param diagnostics where every problem of the tree and its imports is reported
   */
  public TreeParser(Diagnostics diagnostics) {
    this(diagnostics, ImportPolicy.relative());
  }

  /**
   * A parser whose imports {@code policy} resolves.
   *
   * @param diagnostics where every problem of the tree and its imports is reported
   * @param policy where imports may come from, or null for {@link ImportPolicy#relative()}
   */
  public TreeParser(Diagnostics diagnostics, ImportPolicy policy) {
    this.diagnostics = diagnostics;
    this.policy = policy == null ? ImportPolicy.relative() : policy;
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

  /**
   * The parsed tree (possibly partial: check diagnostics for errors).
   *
   * @param file the tree file
   * @return the tree, never null
   */
  public ShadeTree parse(SourceFile file) {
    Path self = absolute(file.path());
    if (self != null) importing.add(self);
    bytesRead = file.text().length();
    try {
      return parseFile(file);
    } finally {
      if (self != null) importing.remove(importing.size() - 1);
    }
  }

  private ShadeTree parseFile(SourceFile file) {
    diagnostics.register(file);
    Declared d = new Declared();
    if (!file.withinLimits(diagnostics)) return resolve(file, d);
    TreeLexer saved = tokens;
    tokens = new TreeLexer(file, diagnostics);
    boolean any = false;
    while (peek().kind() != Kind.EOF) {
      if (peek().kind() == Kind.NEWLINE) {
        tokens.advance();
        continue;
      }
      any = true;
      try {
        statement(file, d);
        endOfStatement();
      } catch (Syntax e) {
        if (e.token.kind() != Kind.BAD || !diagnosticAlreadyThere(e.token)) {
          diagnostics.error(
              DiagnosticCode.TREE_SYNTAX,
              e.token.position(),
              "expected " + e.expected + ", found " + describe(e.token));
        }
        while (peek().kind() != Kind.NEWLINE && peek().kind() != Kind.EOF) tokens.advance();
      }
    }
    tokens = saved;
    if (!any) {
      diagnostics.error(
          DiagnosticCode.TREE_EMPTY,
          file.at(1, 1),
          file.text().isBlank() ? "empty tree file" : "tree file has no statements");
    }
    return resolve(file, d);
  }

  private void statement(SourceFile file, Declared d) {
    Token first = peek();
    if (isKeyword(first, "shader")) {
      tokens.advance();
      String text = expect(Kind.STRING, "a quoted shader name").text();
      if (d.name != null) {
        diagnostics.error(
            DiagnosticCode.TREE_DUPLICATE_STATEMENT,
            first.position(),
            "the shader is already named at " + d.namePosition);
      }
      d.name = text;
      d.namePosition = first.position();
    } else if (isKeyword(first, "node")) {
      tokens.advance();
      Token id = expect(Kind.IDENT, "a node id");
      expect(Kind.EQUALS, "'='");
      Token atom = peek();
      if (atom.kind() != Kind.IDENT && atom.kind() != Kind.STRING) {
        throw new Syntax(atom, "an atom name (quote names such as \"+\" or \"1-x\")");
      }
      tokens.advance();
      List<TreeNode.Binding> bindings =
          peek().kind() == Kind.LPAREN ? bindings(id.text()) : List.of();
      declare(d, new TreeNode(id.text(), atom.text(), id.position(), bindings));
    } else if (isKeyword(first, "feature")) {
      tokens.advance();
      Token featureName = expect(Kind.STRING, "a quoted feature name");
      boolean keep = featureName.text().length() <= Limits.MAX_FEATURE_NAME;
      if (!keep) {
        diagnostics.error(
            DiagnosticCode.LIMIT_FEATURES,
            featureName.position(),
            "the feature name is "
                + featureName.text().length()
                + " characters long; the limit is "
                + Limits.MAX_FEATURE_NAME
                + " (it is written into the comment of every node of the feature)");
      }
      keep = keep && count(FEATURES, 1, first.position());
      skipNewlines();
      expect(Kind.LBRACE, "'{'");
      List<Written> members = new ArrayList<>();
      while (true) {
        skipNewlines();
        Token t = peek();
        if (t.kind() == Kind.RBRACE) {
          tokens.advance();
          break;
        }
        if (t.kind() == Kind.EOF)
          throw new Syntax(t, "'}' to close feature '" + featureName.text() + "'");
        Written member = written("a node id or '}'");
        if (keep && count(MEMBERS, 1, member.position())) members.add(member);
      }
      if (keep) {
        d.featureNames.add(featureName.text());
        d.featurePositions.add(first.position());
        d.featureMembers.add(members);
      }
    } else if (isKeyword(first, "output")) {
      tokens.advance();
      Written id = written("a node id");
      if (d.output != null) {
        diagnostics.error(
            DiagnosticCode.TREE_DUPLICATE_STATEMENT,
            first.position(),
            "the output is already named at " + d.output.position());
      }
      d.output = id;
    } else if (isKeyword(first, "import")) {
      tokens.advance();
      Token path = expect(Kind.STRING, "a quoted file name");
      Token as = expect(Kind.IDENT, "'as'");
      if (!as.text().equals("as")) throw new Syntax(as, "'as'");
      Token prefix = expect(Kind.IDENT, "a prefix for the imported node ids");
      endOfStatement();
      importTree(file, d, path, prefix);
    } else if (isKeyword(first, "merge")) {
      tokens.advance();
      List<Written> merged = new ArrayList<>();
      merged.add(written("a node id"));
      while (peek().kind() == Kind.IDENT) merged.add(written("a node id"));
      if (merged.size() < 2) throw new Syntax(peek(), "a second node id to merge");
      d.merges.add(merged);
    } else if (first.kind() == Kind.IDENT) {
      List<Written> chain = new ArrayList<>();
      chain.add(written("a node id"));
      while (peek().kind() == Kind.ARROW) {
        tokens.advance();
        chain.add(written("a node id"));
      }
      if (chain.size() < 2) throw new Syntax(peek(), "'->'");
      if (count(ARROWS, chain.size() - 1, first.position())) d.chains.add(chain);
    } else {
      throw new Syntax(
          first, "a statement (shader, node, feature, output, import, merge or an arrow chain)");
    }
  }

  private void declare(Declared d, TreeNode node) {
    TreeNode before = d.byId.get(node.id());
    if (before != null) {
      diagnostics.error(
          DiagnosticCode.TREE_DUPLICATE_NODE,
          node.position(),
          "node '" + node.id() + "' is already declared at " + before.position());
    } else if (count(NODES, 1, node.position())) {
      d.byId.put(node.id(), node);
      d.nodes.add(node);
    }
  }

  /**
   * Counts nodes, arrows, features or feature members about to be built; false (reported once for
   * each) past their limit. Every tree file read for this tree counts, and an imported file's again
   * for each import of it, so repeated imports stop here instead of growing exponentially.
   */
  private boolean count(int what, int n, Position at) {
    int limit = LIMITS[what];
    if (built[what] + (long) n <= limit) {
      built[what] += n;
      return true;
    }
    if (!reported[what]) {
      reported[what] = true;
      diagnostics.error(
          CODES[what],
          at,
          "this makes more than "
              + limit
              + " "
              + NAMES[what]
              + " (the limit, counting every tree file read for this tree, an imported file's again for"
              + " each import of it); the rest are left out");
    }
    return false;
  }

  private static final int[] LIMITS = {
    Limits.MAX_NODES, Limits.MAX_ARROWS, Limits.MAX_FEATURES, Limits.MAX_FEATURE_MEMBERS
  };
  private static final DiagnosticCode[] CODES = {
    DiagnosticCode.LIMIT_NODES,
    DiagnosticCode.LIMIT_ARROWS,
    DiagnosticCode.LIMIT_FEATURES,
    DiagnosticCode.LIMIT_FEATURES
  };
  private static final String[] NAMES = {"nodes", "arrows", "features", "feature members"};

  private void importTree(SourceFile file, Declared d, Token pathToken, Token prefix) {
    Position at = pathToken.position();
    Position known = d.prefixes.putIfAbsent(prefix.text(), prefix.position());
    if (known != null) {
      diagnostics.error(
          DiagnosticCode.TREE_DUPLICATE_STATEMENT,
          prefix.position(),
          "prefix '" + prefix.text() + "' is already used by the import at " + known);
      return;
    }
    ShadeTree tree = imported(file, pathToken);
    if (tree == null) return;
    int memberCount = 0;
    for (Feature f : tree.features()) memberCount += f.nodes().size();
    if (!count(NODES, tree.nodes().size(), at)
        || !count(ARROWS, tree.arrows().size(), at)
        || !count(FEATURES, tree.features().size(), at)
        || !count(MEMBERS, memberCount, at)) {
      return;
    }
    String p = prefix.text() + ".";
    for (TreeNode n : tree.nodes()) {
      TreeNode node = new TreeNode(p + n.id(), n.atom(), n.position(), n.bindings());
      TreeNode before = d.byId.putIfAbsent(node.id(), node);
      if (before != null) {
        diagnostics.error(
            DiagnosticCode.TREE_DUPLICATE_NODE,
            node.position(),
            "node '" + node.id() + "' is already declared at " + before.position());
      } else {
        d.nodes.add(node);
      }
    }
    for (Arrow a : tree.arrows())
      d.importedArrows.add(new Arrow(prefixed(p, a.from()), prefixed(p, a.to())));
    for (Feature f : tree.features()) {
      List<Endpoint> members = new ArrayList<>();
      for (Endpoint e : f.nodes()) members.add(prefixed(p, e));
      d.importedFeatures.add(new Feature(f.name(), members, f.position()));
    }
  }

  /**
   * The tree of the file an import names, parsed now or earlier; null after reporting why there is
   * none (refused by the policy, missing, a cycle, nested too deep, too many files or bytes).
   */
  private ShadeTree imported(SourceFile file, Token pathToken) {
    Position at = pathToken.position();
    String name = pathToken.text();
    if (!name.endsWith(".tree")) {
      diagnostics.error(
          DiagnosticCode.TREE_IMPORT_DENIED,
          at,
          "cannot import '" + name + "': only" + " tree files (*.tree) are imported");
      return null;
    }
    Path importer;
    try {
      importer = Path.of(file.path());
    } catch (InvalidPathException e) {
      diagnostics.error(
          DiagnosticCode.TREE_IMPORT_MISSING,
          at,
          "cannot import '"
              + name
              + "': the"
              + " importing tree has no file name to resolve it against");
      return null;
    }
    ImportPolicy.Resolution r = policy.resolve(importer, name);
    if (r.file() == null) {
      diagnostics.error(r.refusal(), at, "cannot import '" + name + "': " + r.reason());
      return null;
    }
    Path target = r.file();
    Path absolute = target.toAbsolutePath().normalize();
    int loop = importing.indexOf(absolute);
    if (loop >= 0) {
      List<String> chain = new ArrayList<>();
      for (Path p : importing.subList(loop, importing.size()))
        chain.add(p.getFileName().toString());
      chain.add(absolute.getFileName().toString());
      diagnostics.error(
          DiagnosticCode.TREE_IMPORT_CYCLE, at, "import cycle: " + String.join(" -> ", chain));
      return null;
    }
    ShadeTree done = parsed.get(absolute);
    if (done != null) return done;
    if (importing.size() > Limits.MAX_IMPORT_DEPTH) {
      diagnostics.error(
          DiagnosticCode.LIMIT_IMPORT_DEPTH,
          at,
          "cannot import '"
              + name
              + "': imports"
              + " are nested more than "
              + Limits.MAX_IMPORT_DEPTH
              + " deep (the limit)");
      return null;
    }
    if (parsed.size() >= Limits.MAX_IMPORTED_FILES) {
      diagnostics.error(
          DiagnosticCode.LIMIT_IMPORTED_FILES,
          at,
          "cannot import '"
              + name
              + "': the"
              + " tree already imports "
              + Limits.MAX_IMPORTED_FILES
              + " files (the limit)");
      return null;
    }
    if (!fitsInBudget(target, name, at)) return null;
    SourceFile source = SourceFile.read(target, diagnostics);
    if (source == null) return null;
    bytesRead += source.text().length();
    importing.add(absolute);
    ShadeTree tree;
    try {
      tree = parseFile(source);
    } finally {
      importing.remove(importing.size() - 1);
    }
    parsed.put(absolute, tree);
    return tree;
  }

  /**
   * True when reading {@code target} keeps this parse's text within {@link Limits#MAX_FILE_BYTES}.
   */
  private boolean fitsInBudget(Path target, String name, Position at) {
    long size;
    try {
      size = Files.size(target);
    } catch (IOException e) {
      return true; // SourceFile.read reports it.
    }
    if (bytesRead + size <= Limits.MAX_FILE_BYTES) return true;
    diagnostics.error(
        DiagnosticCode.LIMIT_FILE_SIZE,
        at,
        "cannot import '"
            + name
            + "': the tree"
            + " and its imports would hold more than "
            + Limits.MAX_FILE_BYTES
            + " bytes (16 MiB, the"
            + " limit for all of them together)");
    return false;
  }

  private static Path absolute(String path) {
    try {
      return Path.of(path).toAbsolutePath().normalize();
    } catch (InvalidPathException e) {
      return null;
    }
  }

  private static Endpoint prefixed(String prefix, Endpoint e) {
    return new Endpoint(prefix + e.node(), e.port(), e.position());
  }

  /**
   * Resolves dotted names now that every node is known (the longest prefix that names a node is the
   * node, one more name is its port), then applies the merges.
   */
  private ShadeTree resolve(SourceFile file, Declared d) {
    List<Arrow> arrows = new ArrayList<>(d.importedArrows);
    for (List<Written> written : d.chains) {
      List<Endpoint> chain = new ArrayList<>();
      for (Written w : written) chain.add(endpoint(w, d));
      checkChainPins(chain, d);
      for (int i = 0; i + 1 < chain.size(); i++)
        arrows.add(new Arrow(chain.get(i), chain.get(i + 1)));
    }
    List<Feature> features = new ArrayList<>(d.importedFeatures);
    for (int i = 0; i < d.featureNames.size(); i++) {
      List<Endpoint> members = new ArrayList<>();
      for (Written w : d.featureMembers.get(i)) members.add(nodeOnly(w, d));
      features.add(new Feature(d.featureNames.get(i), members, d.featurePositions.get(i)));
    }
    Endpoint output = d.output == null ? null : nodeOnly(d.output, d);
    ShadeTree tree =
        new ShadeTree(
            d.name == null ? baseName(file.path()) : d.name,
            file.path(),
            d.nodes,
            arrows,
            features,
            output);
    return d.merges.isEmpty() ? tree : merge(tree, d);
  }

  private void checkChainPins(List<Endpoint> chain, Declared d) {
    for (int i = 1; i + 1 < chain.size(); i++) {
      if (chain.get(i).port() != null && d.byId.containsKey(chain.get(i).node())) {
        diagnostics.error(
            DiagnosticCode.TREE_SYNTAX,
            chain.get(i).position(),
            "a port can only be"
                + " pinned at the ends of an arrow; split the chain to pin '"
                + chain.get(i)
                + "'");
      }
    }
  }

  private static Endpoint endpoint(Written w, Declared d) {
    List<String> n = w.names();
    // The node is all the names, or all but the last, which is then its port.
    for (int k = n.size(); k >= Math.max(1, n.size() - 1); k--) {
      String id = k == 1 ? n.get(0) : String.join(".", n.subList(0, k));
      TreeNode node = d.byId.get(id);
      if (node != null) {
        // The declared id's own string: a large tree's endpoints then share one per node.
        return new Endpoint(node.id(), k < n.size() ? n.get(k) : null, w.position());
      }
    }
    // Unknown: the checker reports the node; a last name stays the port.
    return n.size() == 1
        ? new Endpoint(n.get(0), null, w.position())
        : new Endpoint(
            String.join(".", n.subList(0, n.size() - 1)), n.get(n.size() - 1), w.position());
  }

  private Endpoint nodeOnly(Written w, Declared d) {
    Endpoint e = endpoint(w, d);
    if (e.port() == null) return e;
    String whole = String.join(".", w.names());
    return new Endpoint(whole, null, w.position());
  }

  /**
   * Applies the file's merge statements in order: each folds nodes of the same atom into its first
   * node, which keeps its place. A node merged away is unknown to later statements. Arrows,
   * features and the output are rewritten once at the end (duplicates dropped), so many merges cost
   * no more than one.
   */
  private ShadeTree merge(ShadeTree tree, Declared d) {
    Map<String, TreeNode> alive = new HashMap<>();
    for (TreeNode n : tree.nodes()) alive.put(n.id(), n);
    Map<String, String> into = new HashMap<>();
    for (List<Written> names : d.merges) {
      List<Endpoint> ends = new ArrayList<>();
      for (Written w : names) ends.add(nodeOnly(w, d));
      TreeNode keep = alive.get(ends.get(0).node());
      if (keep == null) {
        diagnostics.error(
            DiagnosticCode.TREE_UNKNOWN_NODE,
            ends.get(0).position(),
            "cannot merge unknown" + " node '" + ends.get(0).node() + "'");
        continue;
      }
      Set<String> gone = new HashSet<>();
      for (Endpoint e : ends.subList(1, ends.size())) {
        TreeNode other = alive.get(e.node());
        if (other == null) {
          diagnostics.error(
              DiagnosticCode.TREE_UNKNOWN_NODE,
              e.position(),
              "cannot merge unknown node '" + e.node() + "'");
        } else if (!other.atom().equals(keep.atom())) {
          diagnostics.error(
              DiagnosticCode.TREE_MERGE_MISMATCH,
              e.position(),
              "cannot merge '"
                  + e.node()
                  + "' ("
                  + other.atom()
                  + ") into '"
                  + keep.id()
                  + "' ("
                  + keep.atom()
                  + "): only nodes of"
                  + " the same atom are one node");
        } else if (!other.bindings().equals(keep.bindings())) {
          diagnostics.error(
              DiagnosticCode.TREE_MERGE_MISMATCH,
              e.position(),
              "cannot merge '"
                  + e.node()
                  + "' into '"
                  + keep.id()
                  + "': their bindings differ ("
                  + other.bindings()
                  + " and "
                  + keep.bindings()
                  + "); one node reads one set of globals");
        } else if (other != keep) {
          gone.add(other.id());
        }
      }
      for (String g : gone) {
        alive.remove(g);
        into.put(g, keep.id());
        d.byId.remove(g);
      }
    }
    if (into.isEmpty()) return tree;
    List<TreeNode> nodes = new ArrayList<>();
    for (TreeNode n : tree.nodes()) if (alive.containsKey(n.id())) nodes.add(n);
    List<Arrow> arrows = new ArrayList<>();
    Set<String> seen = new HashSet<>();
    for (Arrow a : tree.arrows()) {
      Arrow r = new Arrow(renamed(a.from(), into), renamed(a.to(), into));
      if (seen.add(r.from() + "->" + r.to())) arrows.add(r);
    }
    List<Feature> features = new ArrayList<>();
    for (Feature f : tree.features()) {
      List<Endpoint> members = new ArrayList<>();
      Set<String> in = new HashSet<>();
      for (Endpoint e : f.nodes()) {
        Endpoint r = renamed(e, into);
        if (in.add(r.node())) members.add(r);
      }
      features.add(new Feature(f.name(), members, f.position()));
    }
    Endpoint output = tree.output() == null ? null : renamed(tree.output(), into);
    return new ShadeTree(tree.name(), tree.path(), nodes, arrows, features, output);
  }

  /** The endpoint on the node its node was (perhaps in several steps) merged into. */
  private static Endpoint renamed(Endpoint e, Map<String, String> into) {
    String node = e.node();
    String next = into.get(node);
    if (next == null) return e;
    while (next != null) {
      node = next;
      next = into.get(node);
    }
    return new Endpoint(node, e.port(), e.position());
  }

  /**
   * A node id, possibly dotted (an imported node, a port): {@code a}, {@code p.a}, {@code p.a.x}.
   */
  private Written written(String what) {
    Token id = expect(Kind.IDENT, what);
    if (peek().kind() != Kind.DOT) return new Written(List.of(id.text()), id.position());
    List<String> names = new ArrayList<>();
    names.add(id.text());
    while (peek().kind() == Kind.DOT) {
      tokens.advance();
      names.add(expect(Kind.IDENT, "a name after '.'").text());
    }
    return new Written(names, id.position());
  }

  /**
   * {@code (global = name, global = 1.5, global = (1, 0, 0))} after a node's atom: each global at
   * most once, each constant a finite number or a list of two to four.
   */
  private List<TreeNode.Binding> bindings(String node) {
    tokens.advance();
    List<TreeNode.Binding> out = new ArrayList<>();
    Set<String> seen = new HashSet<>();
    while (true) {
      Token global = expect(Kind.IDENT, "a global of the atom to bind");
      expect(Kind.EQUALS, "'='");
      Token value = peek();
      TreeNode.Binding b;
      if (value.kind() == Kind.IDENT) {
        tokens.advance();
        b = new TreeNode.Binding(global.text(), value.text(), null, global.position());
      } else if (value.kind() == Kind.NUMBER) {
        b = new TreeNode.Binding(global.text(), null, List.of(number()), global.position());
      } else if (value.kind() == Kind.LPAREN) {
        tokens.advance();
        List<Double> components = new ArrayList<>();
        components.add(number());
        while (peek().kind() == Kind.COMMA) {
          tokens.advance();
          components.add(number());
        }
        Token close = expect(Kind.RPAREN, "',' or ')'");
        if (components.size() > 4) throw new Syntax(close, "at most four components");
        b = new TreeNode.Binding(global.text(), null, components, global.position());
      } else {
        throw new Syntax(value, "a global's name, a number or a list of numbers such as (1, 0, 0)");
      }
      if (!seen.add(global.text())) {
        diagnostics.error(
            DiagnosticCode.TREE_DUPLICATE_STATEMENT,
            global.position(),
            "global '" + global.text() + "' of node '" + node + "' is already bound");
      } else {
        out.add(b);
      }
      Token next = peek();
      if (next.kind() == Kind.RPAREN) {
        tokens.advance();
        return out;
      }
      if (next.kind() != Kind.COMMA) throw new Syntax(next, "',' or ')'");
      tokens.advance();
    }
  }

  /** A finite number token. */
  private double number() {
    Token t = expect(Kind.NUMBER, "a number");
    try {
      double v = Double.parseDouble(t.text());
      if (Double.isFinite(v) && !t.text().matches(".*[^0-9eE.+-].*")) return v;
    } catch (NumberFormatException e) {
      // reported below
    }
    throw new Syntax(t, "a finite number such as 1, 0.5 or 2.5e-3");
  }

  private boolean diagnosticAlreadyThere(Token bad) {
    return bad.text().startsWith("\"");
  }

  private void endOfStatement() {
    Token t = peek();
    if (t.kind() != Kind.NEWLINE && t.kind() != Kind.EOF) throw new Syntax(t, "end of line");
  }

  private void skipNewlines() {
    while (peek().kind() == Kind.NEWLINE) tokens.advance();
  }

  private Token expect(Kind kind, String what) {
    Token t = peek();
    if (t.kind() != kind) throw new Syntax(t, what);
    tokens.advance();
    return t;
  }

  private Token peek() {
    return tokens.peek(0);
  }

  /** A statement keyword, unless it starts an arrow chain from a node that has its name. */
  private boolean isKeyword(Token t, String word) {
    Kind after = tokens.peek(1).kind();
    return t.kind() == Kind.IDENT
        && t.text().equals(word)
        && after != Kind.ARROW
        && after != Kind.DOT;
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
