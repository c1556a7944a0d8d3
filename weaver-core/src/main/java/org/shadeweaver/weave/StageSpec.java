package org.shadeweaver.weave;

import java.util.List;
import java.util.Set;
import java.util.function.Function;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.source.Position;
import org.shadeweaver.tree.Arrow;
import org.shadeweaver.tree.TreeNode;
import org.shadeweaver.types.SemanticType;

/**
 * What one stage is woven from: its nodes in topological order, the arrows between them, the
 * terminal that takes the stage output, and the type the stage reads each global at. The
 * fragment stage's spec comes from the tree; the vertex stage's from the varyings the fragment
 * stage reads ({@link VertexStage}). Both go through {@link StageWeaver}.
 *
 * @param readType the type the stage reads a global at (a varying after interpolation)
 */
public record StageSpec(String shaderName, String treePath, Stage stage, List<StageNode> nodes,
    List<Arrow> arrows, Atom terminal, Function<Global, SemanticType> readType) {
  public StageSpec {
    nodes = List.copyOf(nodes);
    arrows = List.copyOf(arrows);
  }

  /** The atom of a stage's terminal: one param, the stage output, and no body. */
  public static Atom terminal(String name, Stage stage, String param, SemanticType type,
      String doc) {
    Position here = Position.synthetic("terminal");
    return new Atom(name, stage, List.of(new Port(param, type, null, doc, here)), List.of(),
        List.of(), List.of(), List.of(), -1, Set.of(), false, false, List.of(), "", here, null);
  }

  /**
   * One node of the stage.
   *
   * @param features the tree's features that hold it, in feature order
   * @param writesGlobal the return the body writes straight into the global of the same name (a
   *     vertex stage's varying), or null
   */
  public record StageNode(TreeNode treeNode, Atom atom, List<String> features, String writesGlobal) {
    public StageNode {
      features = List.copyOf(features);
    }
  }
}
