package org.shadeweaver.diagram;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.shadeweaver.program.WovenNode;
import org.shadeweaver.program.WovenProgram;
import org.shadeweaver.tree.ShadeTree;

/**
 * A picture of what the weaver did and why: the abstract tree laid out by the Eclipse Layout Kernel
 * with its features outlined as in the AST paper's editor, optionally beside the woven stage with
 * every inserted coercion (the paper's Figure 1, left beside right), as SVG or as an HTML page with
 * a table of the woven nodes and their links. Same input, same bytes.
 *
 * <pre>{@code
 * WeaveResult r = weaver.weave(WeaveRequest.of(tree));
 * String page = TreeDiagram.of(tree, r.program()).html(TreeDiagram.View.WOVEN);
 * }</pre>
 */
public final class TreeDiagram {
  /** What to draw: the abstract tree alone, or the woven stage beside it. */
  public enum View {
    /** The abstract tree alone: the nodes and arrows an artist drew, in their features. */
    ABSTRACT,
    /** The abstract tree beside the woven stage, coercions and links included. */
    WOVEN
  }

  private final ShadeTree tree;
  private final WovenProgram program;

  private TreeDiagram(ShadeTree tree, WovenProgram program) {
    if (tree == null || program == null)
      throw new IllegalArgumentException("a tree and its woven program");
    this.tree = tree;
    this.program = program;
  }

  /**
   * The diagram of {@code tree}, woven into {@code program} (a {@code WeaveResult.program()}).
   *
   * @param tree the tree
   * @param program the fragment stage woven from it
   * @return the diagram
   */
  public static TreeDiagram of(ShadeTree tree, WovenProgram program) {
    return new TreeDiagram(tree, program);
  }

  /**
   * The diagram as a standalone SVG document.
   *
   * @param view what to draw
   * @return the SVG text
   */
  public String svg(View view) {
    ElkLayouter layouter = new ElkLayouter(FeatureOutlines.largestOffset(tree.features().size()));
    DiagramGraph abstractTree = DiagramGraph.ofTree(tree);
    List<SvgWriter.Panel> panels = new ArrayList<>();
    if (view == View.WOVEN) {
      DiagramGraph woven = DiagramGraph.ofProgram(tree, program);
      long coercions =
          program.nodes().stream().filter(n -> n.role() == WovenNode.Role.COERCION).count();
      panels.add(
          new SvgWriter.Panel(
              "woven: " + coercions + (coercions == 1 ? " coercion" : " coercions") + " inserted",
              "woven",
              layouter.layout(woven)));
    }
    panels.add(new SvgWriter.Panel("abstract tree", "abstract", layouter.layout(abstractTree)));
    return SvgWriter.write(title(), panels);
  }

  /**
   * One HTML page: the diagram inline, then the table of nodes and their links.
   *
   * @param view what to draw
   * @return the HTML text
   */
  public String html(View view) {
    return HtmlWriter.write(tree, program, svg(view), null);
  }

  /**
   * The page with each node's preview beside the diagram ({@code weaver render --node}): tree node
   * id to its thumbnail, in the order shown.
   *
   * @param view the abstract tree, or the woven one with its coercions
   * @param thumbnails each node's preview, by tree node id
   * @return the HTML page
   */
  public String html(View view, Map<String, Thumbnail> thumbnails) {
    return HtmlWriter.write(tree, program, svg(view), thumbnails);
  }

  /**
   * A node's preview: its PNG bytes, or why it has none.
   *
   * @param png the encoded image, or null
   * @param missing why there is no image (a value with no preview); null when there is one
   */
  public record Thumbnail(byte[] png, String missing) {}

  private String title() {
    return tree.name() == null ? tree.path() : tree.name();
  }
}
