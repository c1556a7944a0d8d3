package org.shadeweaver.tree;

import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * A tree's arrows as integer adjacency, its nodes numbered in declaration order: the cycle check
 * and the topological sort walk these arrays rather than maps of boxed lists (a 100,000-node tree
 * has some 200,000 arrows). An arrow to or from an unknown node, or from a node to itself, is left
 * out: the tree checker reports those. When an id is declared twice, the first declaration holds
 * it, as the checker's message says.
 */
public final class TreeGraph {
  private final List<TreeNode> nodes;
  private final Map<String, Integer> index;
  private final int[] childStart;
  private final int[] children;
  private final int[] parentStart;
  private final int[] parents;

  private TreeGraph(ShadeTree tree) {
    nodes = tree.nodes();
    int n = nodes.size();
    index = new HashMap<>(2 * n); // twice the entries: all fit under the 0.75 load factor
    for (int i = 0; i < n; i++) index.putIfAbsent(nodes.get(i).id(), i);
    List<Arrow> arrows = tree.arrows();
    int[] from = new int[arrows.size()];
    int[] to = new int[arrows.size()];
    int count = 0;
    childStart = new int[n + 1];
    parentStart = new int[n + 1];
    for (Arrow a : arrows) {
      int f = index(a.from().node());
      int t = index(a.to().node());
      if (f < 0 || t < 0 || f == t) continue;
      from[count] = f;
      to[count] = t;
      count++;
      childStart[f + 1]++;
      parentStart[t + 1]++;
    }
    for (int i = 0; i < n; i++) {
      childStart[i + 1] += childStart[i];
      parentStart[i + 1] += parentStart[i];
    }
    children = new int[count];
    parents = new int[count];
    int[] nextChild = childStart.clone();
    int[] nextParent = parentStart.clone();
    // In arrow order, so each node's children and parents keep the order the file gives them.
    for (int k = 0; k < count; k++) {
      children[nextChild[from[k]]++] = to[k];
      parents[nextParent[to[k]]++] = from[k];
    }
  }

  /**
   * {@return the arrows of {@code tree} between known, distinct nodes, indexed}
   *
   * @param tree any tree, checked or not
   */
  public static TreeGraph of(ShadeTree tree) {
    return new TreeGraph(tree);
  }

  /** {@return how many nodes the tree declares} */
  public int size() {
    return nodes.size();
  }

  /**
   * {@return the number of the node declared first with that id, or -1}
   *
   * @param id a node id
   */
  public int index(String id) {
    Integer i = index.get(id);
    return i == null ? -1 : i;
  }

  /**
   * {@return the node of that number}
   *
   * @param i a node's number
   */
  public TreeNode node(int i) {
    return nodes.get(i);
  }

  /**
   * {@return how many arrows leave node {@code i}}
   *
   * @param i a node's number
   */
  public int childCount(int i) {
    return childStart[i + 1] - childStart[i];
  }

  /**
   * {@return the node the {@code k}-th arrow out of node {@code i} goes to}
   *
   * @param i a node's number
   * @param k from 0 to {@link #childCount(int)} less one
   */
  public int child(int i, int k) {
    return children[childStart[i] + k];
  }

  /**
   * {@return how many arrows enter node {@code i}}
   *
   * @param i a node's number
   */
  public int parentCount(int i) {
    return parentStart[i + 1] - parentStart[i];
  }

  /**
   * {@return the node the {@code k}-th arrow into node {@code i} comes from}
   *
   * @param i a node's number
   * @param k from 0 to {@link #parentCount(int)} less one
   */
  public int parent(int i, int k) {
    return parents[parentStart[i] + k];
  }
}
