package org.shadeweaver.tree;

import org.shadeweaver.source.Position;

/**
 * {@code node id = Atom}: one use of an atom in a tree.
 *
 * @param id the node's name in the tree, unique in it
 * @param atom the name of the atom the node uses
 * @param position where the node is declared
 */
public record TreeNode(String id, String atom, Position position) {
  /**
   * Checks that the node is complete.
   *
   * @param id the node's name in the tree, unique in it
   * @param atom the name of the atom the node uses
   * @param position where the node is declared
   */
  public TreeNode {
    if (id == null || atom == null || position == null) throw new IllegalArgumentException();
  }
}
