package org.shadeweaver.tree;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;

/**
 * Checks a tree against itself (every arrow, feature and output names a declared node; one output)
 * and against the atom library (every atom exists, every pinned port is a port of its atom).
 */
public final class TreeChecker {
  private TreeChecker() {}

  /** Checks names within the tree; returns the output node id, or null when there is none. */
  public static String checkStructure(ShadeTree tree, Diagnostics diagnostics) {
    Map<String, TreeNode> byId = new HashMap<>();
    for (TreeNode n : tree.nodes()) {
      TreeNode before = byId.putIfAbsent(n.id(), n);
      if (before != null && before != n) {
        diagnostics.error(DiagnosticCode.TREE_DUPLICATE_NODE, n.position(), "node '" + n.id()
            + "' is already declared at " + before.position());
      }
    }
    for (Arrow a : tree.arrows()) {
      known(a.from(), byId, diagnostics);
      known(a.to(), byId, diagnostics);
      if (a.from().node().equals(a.to().node()) && byId.containsKey(a.from().node())) {
        diagnostics.error(DiagnosticCode.TREE_CYCLE, a.from().position(), "node '"
            + a.from().node() + "' has an arrow to itself");
      }
    }
    for (Feature f : tree.features()) for (Endpoint e : f.nodes()) known(e, byId, diagnostics);
    if (tree.nodes().isEmpty()) {
      if (!diagnostics.hasErrors()) {
        diagnostics.error(DiagnosticCode.TREE_EMPTY, new org.shadeweaver.source.Position(tree.path(), 1, 1),
            "the tree declares no nodes");
      }
      return null;
    }
    if (tree.output() != null) {
      return known(tree.output(), byId, diagnostics) ? tree.output().node() : null;
    }
    Set<String> hasOutgoing = new HashSet<>();
    for (Arrow a : tree.arrows()) hasOutgoing.add(a.from().node());
    List<TreeNode> sinks = new ArrayList<>();
    for (TreeNode n : tree.nodes()) if (!hasOutgoing.contains(n.id())) sinks.add(n);
    if (sinks.size() == 1) return sinks.get(0).id();
    if (sinks.isEmpty()) {
      // Every node has an outgoing arrow: there is a cycle, which the sorter reports.
      return null;
    }
    List<String> names = new ArrayList<>();
    for (TreeNode s : sinks) names.add("'" + s.id() + "'");
    diagnostics.error(DiagnosticCode.TREE_NO_OUTPUT, sinks.get(1).position(), "several nodes have"
        + " no outgoing arrow (" + String.join(", ", names) + "); say which is the shader's color"
        + " with 'output ID'");
    return null;
  }

  private static boolean known(Endpoint e, Map<String, TreeNode> byId, Diagnostics diagnostics) {
    if (byId.containsKey(e.node())) return true;
    diagnostics.error(DiagnosticCode.TREE_UNKNOWN_NODE, e.position(), "unknown node '" + e.node()
        + "'" + suggestion(e.node(), byId.keySet()));
    return false;
  }

  /** Checks atoms and pinned ports against the library. */
  public static void checkAtoms(ShadeTree tree, AtomLibrary library, Diagnostics diagnostics) {
    Map<String, Atom> atomOf = new HashMap<>();
    Set<String> names = new HashSet<>();
    for (Atom a : library.atoms()) names.add(a.name());
    for (TreeNode n : tree.nodes()) {
      Atom atom = library.atom(n.atom());
      if (atom == null) {
        diagnostics.error(DiagnosticCode.TREE_UNKNOWN_ATOM, n.position(), "node '" + n.id()
            + "' uses unknown atom '" + n.atom() + "'" + suggestion(n.atom(), names));
      } else {
        atomOf.putIfAbsent(n.id(), atom);
      }
    }
    for (Arrow a : tree.arrows()) {
      port(a.from(), atomOf.get(a.from().node()), false, diagnostics);
      port(a.to(), atomOf.get(a.to().node()), true, diagnostics);
    }
  }

  private static void port(Endpoint e, Atom atom, boolean input, Diagnostics diagnostics) {
    if (e.port() == null || atom == null) return;
    List<Port> ports = input ? atom.params() : atom.returns();
    for (Port p : ports) if (p.name().equals(e.port())) return;
    List<String> names = new ArrayList<>();
    for (Port p : ports) names.add(p.name());
    diagnostics.error(DiagnosticCode.TREE_UNKNOWN_PORT, e.position(), "'" + atom.name() + "' (node '"
        + e.node() + "') has no " + (input ? "param" : "return") + " '" + e.port() + "'"
        + (names.isEmpty() ? "" : " (" + (input ? "params" : "returns") + ": "
        + String.join(", ", names) + ")"));
  }

  private static String suggestion(String name, Set<String> known) {
    String best = null;
    int bestDistance = Integer.MAX_VALUE;
    for (String k : known) {
      int d = distance(name.toLowerCase(java.util.Locale.ROOT), k.toLowerCase(java.util.Locale.ROOT));
      if (d < bestDistance || (d == bestDistance && best != null && k.compareTo(best) < 0)) {
        bestDistance = d;
        best = k;
      }
    }
    return best != null && bestDistance <= Math.max(1, name.length() / 3) ? "; did you mean '" + best + "'?" : "";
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
