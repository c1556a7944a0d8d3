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
  public StageSpec {
    nodes = List.copyOf(nodes);
    arrows = List.copyOf(arrows);
  }

  /** This spec with the type variables of nodes bound (tree id to bindings). */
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

  /** This spec with uniform-only coercions hoisted to the host, or not. */
  public StageSpec withHoistedUniforms(boolean hoist) {
    return new StageSpec(shaderName, treePath, stage, nodes, arrows, terminal, readType, hoist);
  }

  /** The atom of a stage's terminal: one param, the stage output, and no body. */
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
   * One node of the stage.
   *
   * @param features the tree's features that hold it, in feature order
   * @param bindings the codes its type variables take (the spaces space inference chose)
   * @param writes returns the body writes straight into globals (a vertex stage's varyings): port
   *     name to global name
   */
  public record StageNode(
      TreeNode treeNode,
      Atom atom,
      List<String> features,
      Map<String, String> bindings,
      Map<String, String> writes) {
    public StageNode {
      features = List.copyOf(features);
      bindings = Map.copyOf(bindings);
      writes = Map.copyOf(writes);
    }

    /** A node of the tree, its variables bound as given. */
    public static StageNode of(
        TreeNode treeNode, Atom atom, List<String> features, Map<String, String> bindings) {
      return new StageNode(treeNode, atom, features, bindings, Map.of());
    }
  }
}
