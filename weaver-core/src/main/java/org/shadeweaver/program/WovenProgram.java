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
  public WovenProgram {
    nodes = List.copyOf(nodes);
    reads = List.copyOf(reads);
    writes = List.copyOf(writes);
    routines = List.copyOf(routines);
    identifiers = List.copyOf(identifiers);
    decisions = List.copyOf(decisions);
  }

  /** The link decisions for the inputs of the node with that id, in param order. */
  public List<LinkDecision> decisionsFor(int nodeId) {
    return decisions.stream().filter(d -> d.node() == nodeId).toList();
  }

  /** The node of that tree id, or null. */
  public WovenNode node(String treeId) {
    for (WovenNode n : nodes) if (treeId.equals(n.treeId())) return n;
    return null;
  }
}
