package org.shadeweaver.weave;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.tree.Endpoint;
import org.shadeweaver.tree.Feature;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeNode;

/** The spec of the fragment stage: the sorted tree's nodes and arrows, and the pixel terminal. */
public final class FragmentStage {
  private FragmentStage() {}

  /**
   * The spec for {@code sorted} (the tree's nodes the output depends on, in topological order). A
   * varying is read at the type its vertex atom writes, without unit length after interpolation
   * unless {@code renormalize} is false (weave --skip-renormalization). {@code spaces} binds the
   * type variables of space-free nodes (tree id to bindings).
   *
   * @param tree the tree
   * @param sorted the nodes the output depends on, in topological order
   * @param library the atoms, variants resolved from it
   * @param terminal the fragment terminal
   * @param variants the variant names the weave asks for
   * @param renormalize whether unit varyings are renormalized after interpolation
   * @param spaces tree id to the bindings of its type variables
   * @return the fragment stage's spec
   */
  public static StageSpec spec(
      ShadeTree tree,
      List<TreeNode> sorted,
      AtomLibrary library,
      Atom terminal,
      List<String> variants,
      boolean renormalize,
      Map<String, Map<String, String>> spaces) {
    Map<String, List<String>> features = new HashMap<>();
    for (Feature f : tree.features()) {
      for (Endpoint e : f.nodes()) {
        List<String> list = features.computeIfAbsent(e.node(), k -> new ArrayList<>());
        if (!list.contains(f.name())) list.add(f.name());
      }
    }
    List<StageSpec.StageNode> nodes = new ArrayList<>(sorted.size());
    for (TreeNode t : sorted) {
      nodes.add(
          StageSpec.StageNode.of(
              t,
              library.resolve(t.atom(), variants),
              features.getOrDefault(t.id(), List.of()),
              spaces.getOrDefault(t.id(), Map.of())));
    }
    var readType =
        Value.readType(
            Stage.FRAGMENT,
            library.types(),
            renormalize,
            g -> VertexStage.writtenType(library, g, variants));
    return new StageSpec(
        tree.name(), tree.path(), Stage.FRAGMENT, nodes, tree.arrows(), terminal, readType, false);
  }
}
