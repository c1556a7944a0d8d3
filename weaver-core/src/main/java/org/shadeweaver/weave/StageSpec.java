package org.shadeweaver.weave;

import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.Function;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.Operation;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.source.Position;
import org.shadeweaver.space.SpaceNode;
import org.shadeweaver.tree.Arrow;
import org.shadeweaver.tree.TreeNode;
import org.shadeweaver.types.SemanticType;

/**
 * What one stage is woven from: its nodes in topological order, the arrows between them, the
 * terminal that takes the stage output, and the type the stage reads each global at. The fragment
 * stage's spec comes from the tree; the vertex stage's from the varyings the fragment stage reads
 * ({@link VertexStage}). Both go through {@link StageWeaver}.
 *
 * @param readType the type the stage reads a global at (a varying after interpolation)
 * @param hoistUniforms true when coercions of a uniform alone become derived uniforms computed on
 *     the host (space-free trees; a fixed-space tree keeps its atoms' author's choices)
 * @param shaderName the tree's shader name, for the header
 * @param treePath the tree file's path, for the header
 * @param stage the stage this spec weaves
 * @param nodes the nodes, in topological order
 * @param arrows the arrows between them
 * @param terminal the atom that takes the stage output
 */
public record StageSpec(
    String shaderName,
    String treePath,
    Stage stage,
    List<StageNode> nodes,
    List<Arrow> arrows,
    Atom terminal,
    Function<Global, SemanticType> readType,
    boolean hoistUniforms) {
  /**
   * Copies the nodes and arrows.
   *
   * @param shaderName the tree's shader name
   * @param treePath the tree file's path
   * @param stage the stage this spec weaves
   * @param nodes the nodes, in topological order
   * @param arrows the arrows between them
   * @param terminal the atom that takes the stage output
   * @param readType the type the stage reads a global at
   * @param hoistUniforms whether uniform-only coercions become derived uniforms
   */
  public StageSpec {
    nodes = List.copyOf(nodes);
    arrows = List.copyOf(arrows);
  }

  /**
   * This spec with the type variables of nodes bound (tree id to bindings).
   *
   * @param bindings tree id to (variable to code)
   * @return the bound spec
   */
  public StageSpec withBindings(Map<String, Map<String, String>> bindings) {
    if (bindings.isEmpty()) return this;
    List<StageNode> bound = new java.util.ArrayList<>();
    for (StageNode n : nodes) {
      Map<String, String> b = bindings.get(n.treeNode().id());
      bound.add(b == null ? n : new StageNode(n.treeNode(), n.atom(), n.features(), b, n.writes()));
    }
    return new StageSpec(
        shaderName, treePath, stage, bound, arrows, terminal, readType, hoistUniforms);
  }

  /**
   * This spec with uniform-only coercions hoisted to the host, or not.
   *
   * @param hoist whether uniform-only coercions become derived uniforms
   * @return the changed spec
   */
  public StageSpec withHoistedUniforms(boolean hoist) {
    return new StageSpec(shaderName, treePath, stage, nodes, arrows, terminal, readType, hoist);
  }

  /**
   * The atom of a stage's terminal: one param, the stage output, and no body.
   *
   * @param name the terminal's name, shown in comments
   * @param stage the stage it ends
   * @param param the param's name, which the stage output is written from
   * @param type the type of the stage output
   * @param doc what the output is, for comments
   * @return the terminal atom
   */
  public static Atom terminal(
      String name, Stage stage, String param, SemanticType type, String doc) {
    Position here = Position.synthetic("terminal");
    return new Atom(
        name,
        stage,
        List.of(new Port(param, type, null, doc, here)),
        List.of(),
        List.of(),
        List.of(),
        List.of(),
        -1,
        Set.of(),
        false,
        false,
        List.of(),
        Operation.INDEPENDENT,
        "",
        here,
        null);
  }

  /**
   * The nodes as space inference reads them: each tree node with the atom it weaves.
   *
   * @return one per node, in the spec's order
   */
  public List<SpaceNode> spaceNodes() {
    return nodes.stream().map(n -> new SpaceNode(n.treeNode(), n.atom())).toList();
  }

  /**
   * One node of the stage.
   *
   * @param features the tree's features that hold it, in feature order
   * @param bindings the codes its type variables take (the spaces space inference chose)
   * @param writes returns the body writes straight into globals (a vertex stage's varyings): port
   *     name to global name
   * @param treeNode the tree node, or a synthetic one for the vertex stage
   * @param atom the atom it weaves, variants resolved
   */
  public record StageNode(
      TreeNode treeNode,
      Atom atom,
      List<String> features,
      Map<String, String> bindings,
      Map<String, String> writes) {
    /**
     * Copies the collections.
     *
     * @param treeNode the tree node
     * @param atom the atom it weaves
     * @param features the features that hold it
     * @param bindings its type variables' codes
     * @param writes port name to the global it writes
     */
    public StageNode {
      features = List.copyOf(features);
      bindings = Map.copyOf(bindings);
      writes = Map.copyOf(writes);
    }

    /**
     * A node of the tree, its variables bound as given.
     *
     * @param treeNode the tree node
     * @param atom the atom it weaves
     * @param features the features that hold it
     * @param bindings its type variables' codes
     * @return the node, writing no globals
     */
    public static StageNode of(
        TreeNode treeNode, Atom atom, List<String> features, Map<String, String> bindings) {
      return new StageNode(treeNode, atom, features, bindings, Map.of());
    }
  }
}
