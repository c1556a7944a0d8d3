package org.shadeweaver.program;

import java.util.List;
import org.shadeweaver.atoms.Routine;
import org.shadeweaver.atoms.Stage;

/**
 * A woven stage before it becomes text, final: nodes in emission order (each coercion after the
 * value it coerces, the terminal last), the globals they read in first-use order, the varyings a
 * vertex stage writes, and the routines and structs they need, dependencies first. Every node knows
 * its stage and every global its frequency, so later passes (space inference, stage splitting) work
 * on this rather than on text.
 *
 * @param color the identifier the terminal writes to the stage output
 * @param identifiers every identifier of the bodies and routines used, in first-use order (the
 *     writer emits a built-in or type macro only when one of these names it)
 * @param shaderName the tree's shader name, for the header
 * @param treePath the tree file's path, for the header
 * @param stage the stage this is
 * @param nodes the nodes in emission order
 * @param reads the globals read, in first-use order
 * @param writes the varyings a vertex stage writes; none for a fragment stage
 * @param routines the routines and structs needed, dependencies first
 * @param decisions how each input of each atom node and of the terminal was linked and why, in
 *     matching order (the terminal first)
 */
public record WovenProgram(
    String shaderName,
    String treePath,
    Stage stage,
    List<WovenNode> nodes,
    List<WovenGlobal> reads,
    List<WovenGlobal> writes,
    List<Routine> routines,
    String color,
    List<String> identifiers,
    List<LinkDecision> decisions) {
  /**
   * Copies the lists.
   *
   * @param shaderName the tree's shader name
   * @param treePath the tree file's path
   * @param stage the stage this is
   * @param nodes the nodes in emission order
   * @param reads the globals read
   * @param writes the varyings written
   * @param routines the routines and structs needed
   * @param color the identifier the terminal writes
   * @param identifiers every identifier of the bodies and routines used
   * @param decisions how each input was linked and why
   */
  public WovenProgram {
    nodes = List.copyOf(nodes);
    reads = List.copyOf(reads);
    writes = List.copyOf(writes);
    routines = List.copyOf(routines);
    identifiers = List.copyOf(identifiers);
    decisions = List.copyOf(decisions);
  }

  /**
   * The link decisions for the inputs of one node.
   *
   * @param nodeId a woven node's id
   * @return its decisions, in param order
   */
  public List<LinkDecision> decisionsFor(int nodeId) {
    return decisions.stream().filter(d -> d.node() == nodeId).toList();
  }

  /**
   * The node of that tree id, or null.
   *
   * @param treeId a tree node's id
   * @return the node
   */
  public WovenNode node(String treeId) {
    for (WovenNode n : nodes) if (treeId.equals(n.treeId())) return n;
    return null;
  }
}
