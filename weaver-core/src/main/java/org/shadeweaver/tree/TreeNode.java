package org.shadeweaver.tree;

import org.shadeweaver.source.Position;

/** {@code node id = Atom}: one use of an atom in a tree. */
public record TreeNode(String id, String atom, Position position) {
  public TreeNode {
    if (id == null || atom == null || position == null) throw new IllegalArgumentException();
  }
}
