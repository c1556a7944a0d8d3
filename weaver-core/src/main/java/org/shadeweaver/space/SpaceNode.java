package org.shadeweaver.space;

import org.shadeweaver.atoms.Atom;
import org.shadeweaver.tree.TreeNode;

/**
 * One node of a stage as space inference reads it: the tree node and the atom it weaves (a variant,
 * or the stage's terminal). Space inference takes these rather than the weaver's internal stage
 * nodes, so its public signatures name only exported types.
 *
 * @param treeNode the node of the tree, whose id keys every choice
 * @param atom the atom the node weaves, whose params' basis variables make it space-free
 */
public record SpaceNode(TreeNode treeNode, Atom atom) {}
