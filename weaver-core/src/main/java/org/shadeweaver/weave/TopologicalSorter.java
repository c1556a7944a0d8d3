package org.shadeweaver.weave;

import java.util.ArrayList;
import java.util.List;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeGraph;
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
    TreeGraph graph = TreeGraph.of(tree);
    int size = graph.size();
    int[] indegree = new int[size];
    IntHeap ready = new IntHeap(size);
    for (int i = 0; i < size; i++) {
      indegree[i] = graph.parentCount(i);
      if (indegree[i] == 0) ready.add(i);
    }
    int[] order = new int[size];
    int sortedCount = 0;
    while (!ready.isEmpty()) {
      int n = ready.poll();
      order[sortedCount++] = n;
      for (int k = 0; k < graph.childCount(n); k++) {
        int c = graph.child(n, k);
        if (--indegree[c] == 0) ready.add(c);
      }
    }
    if (sortedCount < size) {
      // TreeChecker.checkStructure reports every cycle, and weaving stops there.
      throw new IllegalStateException("a cycle reached the sort; the tree checker reports them");
    }
    boolean[] needed = new boolean[size];
    int[] work = new int[size];
    int out = graph.index(outputId);
    needed[out] = true;
    work[0] = out;
    for (int head = 0, tail = 1; head < tail; head++) {
      int n = work[head];
      for (int k = 0; k < graph.parentCount(n); k++) {
        int p = graph.parent(n, k);
        if (!needed[p]) {
          needed[p] = true;
          work[tail++] = p;
        }
      }
    }
    List<TreeNode> sorted = new ArrayList<>(size);
    for (int n : order) {
      if (n == out) continue; // the output comes last, even when a needed node follows it
      if (needed[n]) {
        sorted.add(graph.node(n));
      } else {
        diagnostics.warning(
            DiagnosticCode.TREE_UNREACHABLE,
            graph.node(n).position(),
            "node '"
                + graph.node(n).id()
                + "' does not lead to the output '"
                + outputId
                + "' and is left out");
      }
    }
    sorted.add(graph.node(out));
    return sorted;
  }

  /** A binary min-heap of node numbers: the ready node declared first comes out first. */
  private static final class IntHeap {
    private final int[] heap;
    private int size;

    IntHeap(int capacity) {
      heap = new int[capacity];
    }

    boolean isEmpty() {
      return size == 0;
    }

    void add(int value) {
      int i = size++;
      while (i > 0 && heap[(i - 1) / 2] > value) {
        heap[i] = heap[(i - 1) / 2];
        i = (i - 1) / 2;
      }
      heap[i] = value;
    }

    int poll() {
      int top = heap[0];
      int last = heap[--size];
      int i = 0;
      while (2 * i + 1 < size) {
        int c = 2 * i + 1;
        if (c + 1 < size && heap[c + 1] < heap[c]) c++;
        if (heap[c] >= last) break;
        heap[i] = heap[c];
        i = c;
      }
      heap[i] = last;
      return top;
    }
  }
}
