package org.shadeweaver.tree;

import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.GlobalKind;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.source.CommentText;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Limits;
import org.shadeweaver.source.Position;

/**
 * Checks a tree against itself (every arrow, feature and output names a declared node; no cycle;
 * one output; a param pinned once; names that can be written into comments; sizes within {@link
 * Limits}) and against the atom library (every atom exists and is a fragment atom, every pinned
 * port is a port of its atom, an {@code @unscoped} atom is used once).
 */
public final class TreeChecker {
  /**
   * Above this many candidates, an unknown name gets no "did you mean" (it would cost too much).
   */
  private static final int MAX_SUGGESTION_CANDIDATES = 2_000;

  private TreeChecker() {}

  /**
   * Checks names within the tree; returns the output node id, or null when there is none.
   *
   * @param tree the tree to check
   * @param diagnostics where problems are reported
   * @return the output node's id, or null
   */
  public static String checkStructure(ShadeTree tree, Diagnostics diagnostics) {
    Position top = new Position(tree.path() == null ? "<tree>" : tree.path(), 1, 1);
    checkText(tree, top, diagnostics);
    if (!withinLimits(tree, top, diagnostics)) return null;
    Map<String, TreeNode> byId = new HashMap<>(2 * tree.nodes().size()); // presized: no rehash
    for (TreeNode n : tree.nodes()) {
      TreeNode before = byId.putIfAbsent(n.id(), n);
      if (before != null && before != n) {
        diagnostics.error(
            DiagnosticCode.TREE_DUPLICATE_NODE,
            n.position(),
            "node '" + n.id() + "' is already declared at " + before.position());
      }
    }
    for (Arrow a : tree.arrows()) {
      known(a.from(), byId, diagnostics);
      known(a.to(), byId, diagnostics);
      if (a.from().node().equals(a.to().node()) && byId.containsKey(a.from().node())) {
        diagnostics.error(
            DiagnosticCode.TREE_CYCLE,
            a.from().position(),
            "node '" + a.from().node() + "' has an arrow to itself");
      }
    }
    for (Feature f : tree.features()) for (Endpoint e : f.nodes()) known(e, byId, diagnostics);
    checkPins(tree, diagnostics);
    if (tree.nodes().isEmpty()) {
      if (!diagnostics.hasErrors()) {
        diagnostics.error(DiagnosticCode.TREE_EMPTY, top, "the tree declares no nodes");
      }
      return null;
    }
    boolean cycle = reportCycle(tree, diagnostics);
    if (tree.output() != null) {
      return known(tree.output(), byId, diagnostics) ? tree.output().node() : null;
    }
    Set<String> hasOutgoing = new HashSet<>();
    for (Arrow a : tree.arrows()) hasOutgoing.add(a.from().node());
    List<TreeNode> sinks = new ArrayList<>();
    for (TreeNode n : tree.nodes()) if (!hasOutgoing.contains(n.id())) sinks.add(n);
    if (sinks.size() == 1) return sinks.get(0).id();
    if (sinks.isEmpty()) {
      // Every node has an outgoing arrow, so the arrows make a cycle, reported above.
      if (!cycle && !diagnostics.hasErrors()) {
        diagnostics.error(
            DiagnosticCode.TREE_NO_OUTPUT,
            tree.nodes().get(0).position(),
            "every node"
                + " has an outgoing arrow; say which is the shader's color with 'output ID'");
      }
      return null;
    }
    List<String> names = new ArrayList<>();
    for (TreeNode s : sinks.subList(0, Math.min(sinks.size(), 20))) names.add("'" + s.id() + "'");
    if (sinks.size() > 20) names.add("and " + (sinks.size() - 20) + " more");
    diagnostics.error(
        DiagnosticCode.TREE_NO_OUTPUT,
        sinks.get(1).position(),
        "several nodes have"
            + " no outgoing arrow ("
            + String.join(", ", names)
            + "); say which is the shader's color"
            + " with 'output ID'");
    return null;
  }

  /**
   * Reports text that would break out of the comments it is written into (a line break or other
   * control character in the path, the shader, feature, node or atom names).
   */
  private static void checkText(ShadeTree tree, Position top, Diagnostics diagnostics) {
    boolean badPath = !safe(tree.path());
    if (badPath) unsafe("the tree's file name", tree.path(), top, diagnostics);
    if (!safe(tree.name()) && !(badPath && tree.path().contains(tree.name()))) {
      unsafe("the shader name", tree.name(), top, diagnostics);
    }
    for (Feature f : tree.features()) {
      if (!safe(f.name()))
        unsafe("feature name", f.name(), position(f.position(), top), diagnostics);
    }
    for (TreeNode n : tree.nodes()) {
      if (!safe(n.id())) unsafe("node id", n.id(), n.position(), diagnostics);
      if (!safe(n.atom())) unsafe("atom name", n.atom(), n.position(), diagnostics);
    }
  }

  private static boolean safe(String text) {
    if (text == null) return true;
    for (int i = 0; i < text.length(); i++)
      if (CommentText.breaksComment(text.charAt(i))) return false;
    return true;
  }

  private static Position position(Position p, Position fallback) {
    return p == null ? fallback : p;
  }

  private static void unsafe(String what, String text, Position at, Diagnostics diagnostics) {
    diagnostics.error(
        DiagnosticCode.TREE_UNSAFE_TEXT,
        at,
        what
            + " '"
            + CommentText.escape(text)
            + "' holds a line break or another control character; it is written into comments of the"
            + " woven shader, where that would end the comment");
  }

  /** Sizes of a tree built in code (a parsed one stopped at them already). */
  private static boolean withinLimits(ShadeTree tree, Position top, Diagnostics diagnostics) {
    if (tree.nodes().size() > Limits.MAX_NODES) {
      diagnostics.error(
          DiagnosticCode.LIMIT_NODES,
          top,
          "the tree has " + tree.nodes().size() + " nodes; the limit is " + Limits.MAX_NODES);
      return false;
    }
    if (tree.arrows().size() > Limits.MAX_ARROWS) {
      diagnostics.error(
          DiagnosticCode.LIMIT_ARROWS,
          top,
          "the tree has " + tree.arrows().size() + " arrows; the limit is " + Limits.MAX_ARROWS);
      return false;
    }
    long members = 0;
    for (Feature f : tree.features()) {
      members += f.nodes().size();
      if (f.name() != null && f.name().length() > Limits.MAX_FEATURE_NAME) {
        diagnostics.error(
            DiagnosticCode.LIMIT_FEATURES,
            position(f.position(), top),
            "the feature"
                + " name is "
                + f.name().length()
                + " characters long; the limit is "
                + Limits.MAX_FEATURE_NAME);
        return false;
      }
    }
    if (tree.features().size() > Limits.MAX_FEATURES || members > Limits.MAX_FEATURE_MEMBERS) {
      diagnostics.error(
          DiagnosticCode.LIMIT_FEATURES,
          top,
          "the tree has "
              + tree.features().size()
              + " features with "
              + members
              + " members; the limits are "
              + Limits.MAX_FEATURES
              + " and "
              + Limits.MAX_FEATURE_MEMBERS);
      return false;
    }
    return true;
  }

  /** A param reads one value: a second arrow pinned to the same port is an error, not ignored. */
  private static void checkPins(ShadeTree tree, Diagnostics diagnostics) {
    Map<String, Arrow> pinned = new HashMap<>();
    for (Arrow a : tree.arrows()) {
      if (a.to().port() == null) continue;
      Arrow before = pinned.putIfAbsent(a.to().node() + "\n" + a.to().port(), a);
      if (before != null) {
        diagnostics.error(
            DiagnosticCode.TREE_PINNED_TWICE,
            a.to().position(),
            "param '"
                + a.to().port()
                + "' of node '"
                + a.to().node()
                + "' is already pinned to '"
                + before.from()
                + "' at "
                + before.to().position()
                + "; a param reads one value");
      }
    }
  }

  /**
   * Finds a cycle with Kahn's algorithm (arrows to self are reported apart) and reports the first,
   * walked back from the first node declared in it; true when there is one.
   */
  private static boolean reportCycle(ShadeTree tree, Diagnostics diagnostics) {
    TreeGraph graph = TreeGraph.of(tree);
    int size = graph.size();
    int[] indegree = new int[size];
    for (int i = 0; i < size; i++) indegree[i] = graph.parentCount(i);
    int[] ready = new int[size];
    int readyCount = 0;
    for (int i = 0; i < size; i++) if (indegree[i] == 0) ready[readyCount++] = i;
    int sorted = 0;
    while (readyCount > 0) {
      int n = ready[--readyCount];
      sorted++;
      for (int k = 0; k < graph.childCount(n); k++) {
        int c = graph.child(n, k);
        if (--indegree[c] == 0) ready[readyCount++] = c;
      }
    }
    if (sorted == size) return false;
    int start = -1;
    for (int i = 0; i < size && start < 0; i++) if (indegree[i] > 0) start = i;
    List<Integer> path = new ArrayList<>();
    Map<Integer, Integer> seen = new HashMap<>();
    int n = start;
    while (!seen.containsKey(n)) {
      seen.put(n, path.size());
      path.add(n);
      int next = -1;
      for (int k = 0; k < graph.parentCount(n); k++) {
        int p = graph.parent(n, k);
        if (indegree[p] > 0) {
          next = p;
          break;
        }
      }
      n = next;
    }
    List<Integer> cycle = new ArrayList<>(path.subList(seen.get(n), path.size()));
    Collections.reverse(cycle);
    // Start the message at the node declared first, so it reads in the file's order.
    Collections.rotate(cycle, -cycle.indexOf(Collections.min(cycle)));
    StringBuilder text = new StringBuilder();
    int shown = 0;
    for (int c : cycle) {
      if (shown++ == 50) {
        text.append("... (").append(cycle.size() - 50).append(" more) -> ");
        break;
      }
      text.append("'").append(graph.node(c).id()).append("' -> ");
    }
    text.append("'").append(graph.node(cycle.get(0)).id()).append("'");
    Set<Integer> members = new HashSet<>(cycle);
    Position at = graph.node(start).position();
    for (Arrow a : tree.arrows()) {
      int from = graph.index(a.from().node());
      int to = graph.index(a.to().node());
      if (members.contains(from) && members.contains(to)) {
        at = a.from().position();
        break;
      }
    }
    diagnostics.error(DiagnosticCode.TREE_CYCLE, at, "the arrows make a cycle: " + text);
    return true;
  }

  private static boolean known(Endpoint e, Map<String, TreeNode> byId, Diagnostics diagnostics) {
    if (byId.containsKey(e.node())) return true;
    diagnostics.error(
        DiagnosticCode.TREE_UNKNOWN_NODE,
        e.position(),
        "unknown node '" + e.node() + "'" + suggestion(e.node(), byId.keySet()));
    return false;
  }

  /**
   * Checks atoms and pinned ports against the library: every atom exists and belongs to the
   * fragment stage (a tree is the fragment stage), and an {@code @unscoped} atom, whose locals live
   * in main's scope, is used by one node only.
   *
   * @param tree a tree whose structure was checked
   * @param library the atoms the tree's nodes name
   * @param diagnostics where problems are reported
   */
  public static void checkAtoms(ShadeTree tree, AtomLibrary library, Diagnostics diagnostics) {
    Map<String, Atom> atomOf = new HashMap<>();
    Set<String> names = null;
    Map<String, TreeNode> unscoped = new HashMap<>();
    for (TreeNode n : tree.nodes()) {
      Atom atom = library.atom(n.atom());
      if (atom == null) {
        if (names == null) {
          names = new HashSet<>();
          for (Atom a : library.atoms()) names.add(a.name());
        }
        diagnostics.error(
            DiagnosticCode.TREE_UNKNOWN_ATOM,
            n.position(),
            "node '"
                + n.id()
                + "' uses unknown atom '"
                + n.atom()
                + "'"
                + suggestion(n.atom(), names));
        continue;
      }
      atomOf.putIfAbsent(n.id(), atom);
      for (TreeNode.Binding b : n.bindings()) checkBinding(n, atom, b, library, diagnostics);
      if (atom.stage() != Stage.FRAGMENT) {
        diagnostics.error(
            DiagnosticCode.TREE_WRONG_STAGE,
            n.position(),
            "node '"
                + n.id()
                + "' uses '"
                + atom.name()
                + "', a "
                + atom.stage().name().toLowerCase(Locale.ROOT)
                + "-stage atom; a"
                + " tree is woven as the fragment stage (the weaver adds the vertex stage itself)");
      }
      if (atom.unscoped()) {
        TreeNode first = unscoped.putIfAbsent(atom.name(), n);
        if (first != null) {
          diagnostics.error(
              DiagnosticCode.TREE_UNSCOPED_TWICE,
              n.position(),
              "node '"
                  + n.id()
                  + "' uses '"
                  + atom.name()
                  + "', which node '"
                  + first.id()
                  + "' ("
                  + first.position()
                  + ") uses already; it is @unscoped, so its locals live in main's scope and a second"
                  + " use would declare them twice");
        }
      }
    }
    for (Arrow a : tree.arrows()) {
      port(a.from(), atomOf.get(a.from().node()), false, diagnostics);
      port(a.to(), atomOf.get(a.to().node()), true, diagnostics);
    }
    checkWovenSize(tree, library, diagnostics);
  }

  /**
   * Every node copies its atom's body into the shader: the bodies together are bounded before
   * weaving ({@link Limits#MAX_WOVEN_BODIES}), reported at the node that goes past the limit.
   */
  private static void checkWovenSize(ShadeTree tree, AtomLibrary library, Diagnostics diagnostics) {
    long total = 0;
    for (TreeNode n : tree.nodes()) {
      Atom atom = library.atom(n.atom());
      if (atom == null) continue;
      total += atom.body().length();
      if (total > Limits.MAX_WOVEN_BODIES) {
        diagnostics.error(
            DiagnosticCode.LIMIT_WOVEN_SIZE,
            n.position(),
            "with node '"
                + n.id()
                + "' the atom bodies this tree weaves exceed "
                + Limits.MAX_WOVEN_BODIES
                + " characters"
                + " together (the limit; each node copies its atom's body)");
        return;
      }
    }
  }

  /**
   * A binding names a global the node's atom reads; a name binds it to a global of the same kind
   * and type (a library global of that name must have them), a constant only a float uniform, with
   * as many components as its GLSL type.
   */
  private static void checkBinding(
      TreeNode n, Atom atom, TreeNode.Binding b, AtomLibrary library, Diagnostics diagnostics) {
    Global g = library.readGlobal(atom, b.global());
    String where = "node '" + n.id() + "' (" + atom.name() + ")";
    if (g == null) {
      Set<String> read = new java.util.TreeSet<>();
      for (Global own : atom.globals()) read.add(own.name());
      for (Port p : atom.params()) if (p.defaultGlobal() != null) read.add(p.defaultGlobal());
      diagnostics.error(
          DiagnosticCode.TREE_BAD_BINDING,
          b.position(),
          where
              + " reads no global '"
              + b.global()
              + "'"
              + (read.isEmpty() ? "" : " (its globals: " + String.join(", ", read) + ")"));
      return;
    }
    if (b.name() != null) {
      String clash = library.nameClash(b.name());
      Global other = library.global(b.name());
      if (!b.name().matches("[A-Za-z_][A-Za-z0-9_]*")) {
        // The tree's names may be any letters; this one becomes a GLSL identifier.
        diagnostics.error(
            DiagnosticCode.TREE_BAD_BINDING,
            b.position(),
            "'"
                + b.name()
                + "' cannot name a global of "
                + where
                + ": GLSL names are ASCII letters, digits and '_'");
      } else if (clash != null) {
        diagnostics.error(
            DiagnosticCode.TREE_BAD_BINDING,
            b.position(),
            "'" + b.name() + "' cannot name a global of " + where + ": it is " + clash);
      } else if (other != null && (other.kind() != g.kind() || !other.type().equals(g.type()))) {
        diagnostics.error(
            DiagnosticCode.TREE_BAD_BINDING,
            b.position(),
            "'"
                + b.name()
                + "' is the library's "
                + other.kind().name().toLowerCase(Locale.ROOT)
                + " "
                + other.type()
                + " ("
                + other.position()
                + "), but '"
                + g.name()
                + "' of "
                + where
                + " is a "
                + g.kind().name().toLowerCase(Locale.ROOT)
                + " "
                + g.type()
                + "; a global means one thing everywhere");
      }
      return;
    }
    String storage = g.type().storage();
    int components =
        storage == null
            ? 0
            : switch (storage) {
              case "float" -> 1;
              case "vec2" -> 2;
              case "vec3" -> 3;
              case "vec4" -> 4;
              default -> 0;
            };
    if (g.kind() != GlobalKind.UNIFORM || components == 0) {
      diagnostics.error(
          DiagnosticCode.TREE_BAD_BINDING,
          b.position(),
          "'"
              + g.name()
              + "' of "
              + where
              + " is a "
              + g.kind().name().toLowerCase(Locale.ROOT)
              + " "
              + g.type()
              + "; only float uniforms (float, vec2, vec3, vec4) take a constant");
    } else if (b.constant().size() != components) {
      diagnostics.error(
          DiagnosticCode.TREE_BAD_BINDING,
          b.position(),
          "'"
              + g.name()
              + "' of "
              + where
              + " is a "
              + storage
              + ", so its constant has "
              + components
              + (components == 1 ? " number" : " numbers, such as (1, 0.5, 0.25)")
              + ", not "
              + b.constant().size());
    }
  }

  private static void port(Endpoint e, Atom atom, boolean input, Diagnostics diagnostics) {
    if (e.port() == null || atom == null) return;
    List<Port> ports = input ? atom.params() : atom.returns();
    for (Port p : ports) if (p.name().equals(e.port())) return;
    List<String> names = new ArrayList<>();
    for (Port p : ports) names.add(p.name());
    diagnostics.error(
        DiagnosticCode.TREE_UNKNOWN_PORT,
        e.position(),
        "'"
            + atom.name()
            + "' (node '"
            + e.node()
            + "') has no "
            + (input ? "param" : "return")
            + " '"
            + e.port()
            + "'"
            + (names.isEmpty()
                ? ""
                : " (" + (input ? "params" : "returns") + ": " + String.join(", ", names) + ")"));
  }

  private static String suggestion(String name, Set<String> known) {
    if (known.size() > MAX_SUGGESTION_CANDIDATES || name.length() > 64) return "";
    String best = null;
    int bestDistance = Integer.MAX_VALUE;
    for (String k : known) {
      if (k.length() > 64) continue;
      int d = distance(name.toLowerCase(Locale.ROOT), k.toLowerCase(Locale.ROOT));
      if (d < bestDistance || (d == bestDistance && best != null && k.compareTo(best) < 0)) {
        bestDistance = d;
        best = k;
      }
    }
    return best != null && bestDistance <= Math.max(1, name.length() / 3)
        ? "; did you mean '" + best + "'?"
        : "";
  }

  private static int distance(String a, String b) {
    int[] prev = new int[b.length() + 1];
    int[] cur = new int[b.length() + 1];
    for (int j = 0; j <= b.length(); j++) prev[j] = j;
    for (int i = 1; i <= a.length(); i++) {
      cur[0] = i;
      for (int j = 1; j <= b.length(); j++) {
        int cost = a.charAt(i - 1) == b.charAt(j - 1) ? 0 : 1;
        cur[j] = Math.min(Math.min(cur[j - 1] + 1, prev[j] + 1), prev[j - 1] + cost);
      }
      int[] t = prev;
      prev = cur;
      cur = t;
    }
    return prev[b.length()];
  }
}
