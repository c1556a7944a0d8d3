package org.shadeweaver.diagram;

import java.util.Base64;
import java.util.HashMap;
import java.util.Map;
import org.shadeweaver.program.WovenNode;
import org.shadeweaver.program.WovenProgram;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeNode;

/**
 * One self-contained page: the diagram as inline SVG, then a table of the woven nodes in emission
 * order (id, tree node, atom, features, every input with the value it reads and the node that makes
 * it, as a link to that node's row, and the outputs), and the tree nodes the output does not depend
 * on, which weaving dropped.
 */
final class HtmlWriter {
  private static final String STYLE =
      """
      body { font-family: DejaVu Sans, sans-serif; margin: 24px; color: #1d2a44; }
      code, td { font-family: DejaVu Sans Mono, monospace; font-size: 12px; }
      table { border-collapse: collapse; margin-top: 16px; }
      th, td { border: 1px solid #c8cdd8; padding: 4px 8px; text-align: left; vertical-align: top; }
      th { background: #eef1f7; }
      tr.coercion td { color: #5f6570; background: #fafafa; }
      tr:target td { background: #fff6d5; }
      ul { margin: 0; padding-left: 16px; }
      .why { color: #5f6570; }
      .page { display: flex; align-items: flex-start; gap: 24px; }
      .previews { display: flex; flex-wrap: wrap; gap: 8px; max-width: 480px; }
      .preview { margin: 0; font-size: 11px; text-align: center; width: 136px; }
      .preview img { display: block; width: 128px; height: 128px; border: 1px solid #c8cdd8;
        image-rendering: pixelated; margin: 0 auto; }
      .preview figcaption { font-family: DejaVu Sans Mono, monospace; overflow-wrap: anywhere; }
      """;

  private HtmlWriter() {}

  /** The page; {@code thumbnails} (tree node id to preview) beside the diagram, when not null. */
  static String write(
      ShadeTree tree,
      WovenProgram program,
      String svg,
      Map<String, TreeDiagram.Thumbnail> thumbnails) {
    StringBuilder html = new StringBuilder();
    String name = tree.name() == null ? tree.path() : tree.name();
    html.append("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>")
        .append(Xml.escape(name))
        .append(": shade tree</title>\n<style>\n")
        .append(STYLE)
        .append("</style>\n</head>\n<body>\n<h1>")
        .append(Xml.escape(name))
        .append("</h1>\n")
        .append("<p><code>")
        .append(Xml.escape(tree.path()))
        .append("</code></p>\n")
        .append("<div class=\"page\">\n<figure>\n")
        .append(svg)
        .append("</figure>\n");
    if (thumbnails != null) previews(html, thumbnails);
    html.append("</div>\n");
    table(html, tree, program);
    html.append("</body>\n</html>\n");
    return html.toString();
  }

  /**
   * Each node's value as the pixel colour, inline as a PNG data URI so the page stays one file: a
   * scalar grey, a colour itself, a direction or normal 0.5 + 0.5 v, a texture coordinate
   * red-green.
   */
  private static void previews(StringBuilder html, Map<String, TreeDiagram.Thumbnail> thumbnails) {
    html.append("<section class=\"previews\" aria-label=\"node previews\">\n");
    for (Map.Entry<String, TreeDiagram.Thumbnail> e : thumbnails.entrySet()) {
      String id = Xml.escape(e.getKey());
      html.append("<figure class=\"preview\" data-node=\"").append(id).append("\">");
      TreeDiagram.Thumbnail t = e.getValue();
      if (t.png() != null) {
        html.append("<img alt=\"preview of node ")
            .append(id)
            .append("\" src=\"data:image/png;base64,")
            .append(Base64.getEncoder().encodeToString(t.png()))
            .append("\">");
      } else {
        html.append("<span class=\"why\">no preview: ")
            .append(Xml.escape(t.missing()))
            .append("</span>");
      }
      html.append("<figcaption>").append(id).append("</figcaption></figure>\n");
    }
    html.append("</section>\n");
  }

  private static void table(StringBuilder html, ShadeTree tree, WovenProgram program) {
    Map<Integer, WovenNode> byId = new HashMap<>();
    for (WovenNode n : program.nodes()) byId.put(n.id(), n);
    html.append("<table class=\"nodes\">\n<thead><tr><th>#</th><th>node</th><th>atom</th>")
        .append("<th>features</th><th>inputs</th><th>outputs</th></tr></thead>\n<tbody>\n");
    for (WovenNode n : program.nodes()) {
      html.append("<tr id=\"node-")
          .append(n.id())
          .append("\" class=\"")
          .append(n.role().name().toLowerCase(java.util.Locale.ROOT))
          .append("\"><td>")
          .append(n.id())
          .append("</td><td>")
          .append(Xml.escape(nodeName(n)))
          .append("</td><td>")
          .append(Xml.escape(n.atomName()));
      if (n.coercion() != null) {
        html.append("<br><span class=\"why\">")
            .append(n.coercion().from())
            .append(" -&gt; ")
            .append(n.coercion().to())
            .append(", cost ")
            .append(n.coercion().cost())
            .append("</span>");
      }
      html.append("</td><td>")
          .append(Xml.escape(String.join(", ", n.features())))
          .append("</td><td><ul>");
      for (WovenNode.Input in : n.inputs()) input(html, in, byId);
      html.append("</ul></td><td><ul>");
      for (WovenNode.Output out : n.outputs()) {
        html.append("<li><code>")
            .append(Xml.escape(out.local()))
            .append("</code> : ")
            .append(out.type())
            .append("</li>");
      }
      html.append("</ul></td></tr>\n");
    }
    for (TreeNode t : tree.nodes()) {
      if (program.node(t.id()) != null) continue;
      html.append("<tr class=\"dropped\"><td></td><td>")
          .append(Xml.escape(t.id()))
          .append("</td><td>")
          .append(Xml.escape(t.atom()))
          .append(
              "</td><td colspan=\"3\" class=\"why\">not woven: no output reads it (see the warnings)")
          .append("</td></tr>\n");
    }
    html.append("</tbody>\n</table>\n");
  }

  private static void input(StringBuilder html, WovenNode.Input in, Map<Integer, WovenNode> byId) {
    html.append("<li><code>").append(Xml.escape(in.param())).append("</code> &lt;- ");
    WovenNode producer = byId.get(in.producer());
    if (producer != null) {
      html.append("<a href=\"#node-")
          .append(producer.id())
          .append("\"><code>")
          .append(Xml.escape(in.value()))
          .append("</code></a>");
    } else {
      html.append("<code>").append(Xml.escape(in.value())).append("</code>");
    }
    html.append(" : ")
        .append(in.valueType())
        .append(" <span class=\"why\">")
        .append(Xml.escape(why(in, producer)))
        .append("</span></li>");
  }

  /** Why the input reads what it reads, in words. */
  private static String why(WovenNode.Input in, WovenNode producer) {
    return switch (in.source()) {
      case PARENT -> producer == null ? "from the global" : "from " + producer.label();
      case DEFAULT_GLOBAL ->
          producer == null
              ? "the default global"
              : "the default global, through " + producer.label();
      case NEW_UNIFORM -> "a uniform the weaver introduced";
      case CONSTANT -> "a constant the tree binds the default global to";
    };
  }

  private static String nodeName(WovenNode n) {
    return switch (n.role()) {
      case ATOM -> n.treeId();
      case COERCION -> "coercion";
      case TERMINAL -> "terminal";
    };
  }
}
