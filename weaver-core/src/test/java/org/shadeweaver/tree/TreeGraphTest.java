package org.shadeweaver.tree;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.shadeweaver.source.Position;

class TreeGraphTest {
  private static List<String> children(TreeGraph g, String id) {
    int i = g.index(id);
    List<String> out = new ArrayList<>();
    for (int k = 0; k < g.childCount(i); k++) out.add(g.node(g.child(i, k)).id());
    return out;
  }

  private static List<String> parents(TreeGraph g, String id) {
    int i = g.index(id);
    List<String> out = new ArrayList<>();
    for (int k = 0; k < g.parentCount(i); k++) out.add(g.node(g.parent(i, k)).id());
    return out;
  }

  private static Arrow arrow(String from, String to) {
    Position here = Position.synthetic("test");
    return new Arrow(new Endpoint(from, null, here), new Endpoint(to, null, here));
  }

  @Test
  void arrowsKeepTheFilesOrderPerNode() {
    ShadeTree tree =
        ShadeTree.builder("t")
            .node("a", "A")
            .node("b", "B")
            .node("c", "C")
            .arrow("a", "c")
            .arrow("b", "c")
            .arrow("a.out", "b.in")
            .build();
    TreeGraph g = TreeGraph.of(tree);
    assertEquals(3, g.size());
    assertEquals(List.of("c", "b"), children(g, "a"));
    assertEquals(List.of("a", "b"), parents(g, "c"));
    assertEquals(List.of("a"), parents(g, "b"));
    assertEquals(List.of(), children(g, "c"));
  }

  @Test
  void selfUnknownAndRepeatedIdsAreLeftToTheChecker() {
    // Built as the record, not with the builder, which refuses such a tree.
    Position here = Position.synthetic("test");
    List<TreeNode> nodes =
        List.of(
            new TreeNode("a", "A", here),
            new TreeNode("b", "B", here),
            new TreeNode("a", "Again", here));
    List<Arrow> arrows =
        List.of(arrow("a", "a"), arrow("a", "ghost"), arrow("ghost", "b"), arrow("a", "b"));
    ShadeTree tree = new ShadeTree("t", "t.tree", nodes, arrows, List.of(), null);
    TreeGraph g = TreeGraph.of(tree);
    assertEquals(3, g.size(), "every declaration is numbered");
    assertEquals(0, g.index("a"), "the first declaration holds a repeated id");
    assertEquals("A", g.node(g.index("a")).atom());
    assertEquals(-1, g.index("ghost"));
    assertEquals(List.of("b"), children(g, "a"));
    assertEquals(List.of("a"), parents(g, "b"));
    assertEquals(0, g.childCount(2), "the repeated declaration has no arrows of its own");
  }
}
