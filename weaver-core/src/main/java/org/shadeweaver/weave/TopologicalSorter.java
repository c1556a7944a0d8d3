package org.shadeweaver.weave;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.PriorityQueue;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.tree.Arrow;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeNode;

/**
 * Kahn's topological sort that, among ready nodes, always takes the one declared first, so the
 * order (and with it every node id and the output) depends only on the tree file, and drops (with a
 * warning) nodes the output does not depend on. Cycles are reported earlier, by TreeChecker.
 */
public final class TopologicalSorter {
  private TopologicalSorter() {}

  /**
   * The nodes the output depends on, the output last (the tree is acyclic: TreeChecker says so).
   *
   * @param tree an acyclic tree
   * @param outputId the output node's id
   * @param diagnostics where nodes the output does not depend on are reported
   * @return the nodes in topological order
   */
  public static List<TreeNode> sort(ShadeTree tree, String outputId, Diagnostics diagnostics) {
    List<TreeNode> nodes = tree.nodes();
    Map<String, Integer> index = new HashMap<>();
    for (int i = 0; i < nodes.size(); i++) index.put(nodes.get(i).id(), i);
    List<List<Integer>> children = new ArrayList<>();
    List<List<Integer>> parents = new ArrayList<>();
    for (int i = 0; i < nodes.size(); i++) {
      children.add(new ArrayList<>());
      parents.add(new ArrayList<>());
    }
    int[] indegree = new int[nodes.size()];
    for (Arrow a : tree.arrows()) {
      Integer from = index.get(a.from().node());
      Integer to = index.get(a.to().node());
      if (from == null || to == null) continue;
      children.get(from).add(to);
      parents.get(to).add(from);
      indegree[to]++;
    }
    PriorityQueue<Integer> ready = new PriorityQueue<>();
    for (int i = 0; i < nodes.size(); i++) if (indegree[i] == 0) ready.add(i);
    List<Integer> order = new ArrayList<>(nodes.size());
    while (!ready.isEmpty()) {
      int n = ready.poll();
      order.add(n);
      for (int c : children.get(n)) if (--indegree[c] == 0) ready.add(c);
    }
    if (order.size() < nodes.size()) {
      // TreeChecker.checkStructure reports every cycle, and weaving stops there.
      throw new IllegalStateException("a cycle reached the sort; the tree checker reports them");
    }
    boolean[] needed = new boolean[nodes.size()];
    Deque<Integer> work = new ArrayDeque<>();
    int out = index.get(outputId);
    needed[out] = true;
    work.add(out);
    while (!work.isEmpty()) {
      for (int p : parents.get(work.poll())) {
        if (!needed[p]) {
          needed[p] = true;
          work.add(p);
        }
      }
    }
    List<TreeNode> sorted = new ArrayList<>();
    for (int n : order) {
      if (needed[n]) {
        sorted.add(nodes.get(n));
      } else {
        diagnostics.warning(
            DiagnosticCode.TREE_UNREACHABLE,
            nodes.get(n).position(),
            "node '"
                + nodes.get(n).id()
                + "' does not lead to the output '"
                + outputId
                + "' and is left out");
      }
    }
    // The output must come last even when another needed node is declared after it.
    sorted.remove(nodes.get(out));
    sorted.add(nodes.get(out));
    return sorted;
  }
}
