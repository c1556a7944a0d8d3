package org.shadeweaver.diagram;

import java.util.List;

/**
 * Writes laid-out panels side by side as one SVG document: per panel its title, links, boxes and
 * feature outlines (composited over the graph, as the AST paper does); below them a legend of the
 * features with their colours and offsets. Tree nodes are drawn solid; inserted coercions, the
 * globals they read and the links they make are dimmed, like the weaver's glue in the paper's
 * figures. Every element that a reader (or a test) looks for carries a class and a data attribute:
 * {@code node}, {@code coercion}, {@code global}, {@code terminal}, {@code link}, {@code
 * feature-outline}.
 */
final class SvgWriter {
  /** A titled panel; {@code prefix} keeps its mask ids apart from another panel's. */
  record Panel(String title, String prefix, Layout layout) {}

  static final int MARGIN = 16;
  static final int PANEL_GAP = 48;
  static final int TITLE_HEIGHT = 28;
  static final int LEGEND_ROW = 20;

  private static final String INK = "#1d2a44";
  private static final String DIM = "#8a8f99";
  private static final String WOVEN_LEGEND =
      "inserted by the weaver: coercion (from -> to type, cost), the global it reads, the output";

  private SvgWriter() {}

  static String write(String title, List<Panel> panels) {
    int width = MARGIN;
    int height = 0;
    for (Panel p : panels) {
      width += p.layout().width() + MARGIN;
      height = Math.max(height, p.layout().height());
    }
    width += PANEL_GAP * (panels.size() - 1);
    List<String> features = panels.get(0).layout().graph().features();
    width = Math.max(width, legendWidth(features, panels.size() > 1));
    int legendTop = MARGIN + TITLE_HEIGHT + height + 8;
    int legendRows = features.size() + (panels.size() > 1 ? 1 : 0);
    int total = legendTop + legendRows * LEGEND_ROW + MARGIN;

    StringBuilder svg = new StringBuilder();
    svg.append("<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"tree-diagram\" width=\"")
        .append(width)
        .append("\" height=\"")
        .append(total)
        .append("\" viewBox=\"0 0 ")
        .append(width)
        .append(' ')
        .append(total)
        .append("\" font-family=\"DejaVu Sans Mono, monospace\" font-size=\"")
        .append(ElkLayouter.FONT_SIZE)
        .append("\">\n");
    svg.append("<title>").append(Xml.escape(title)).append("</title>\n");
    svg.append("<defs>\n");
    marker(svg, "arrow", INK);
    marker(svg, "arrow-dim", DIM);
    for (Panel p : panels) FeatureOutlines.writeMasks(svg, p.layout(), p.prefix());
    svg.append("</defs>\n");
    svg.append("<rect class=\"background\" width=\"")
        .append(width)
        .append("\" height=\"")
        .append(total)
        .append("\" fill=\"#ffffff\"/>\n");
    int x = MARGIN;
    for (Panel p : panels) {
      panel(svg, p, x, MARGIN);
      x += p.layout().width() + MARGIN + PANEL_GAP;
    }
    legend(svg, features, panels.size() > 1, legendTop);
    svg.append("</svg>\n");
    return svg.toString();
  }

  private static void panel(StringBuilder svg, Panel p, int x, int y) {
    svg.append("<g class=\"panel\" data-panel=\"")
        .append(p.prefix())
        .append("\" transform=\"translate(")
        .append(x)
        .append(',')
        .append(y)
        .append(")\">\n");
    svg.append(
            "<text class=\"panel-title\" x=\"0\" y=\"16\" font-size=\"14\" font-weight=\"bold\" fill=\"")
        .append(INK)
        .append("\">")
        .append(Xml.escape(p.title()))
        .append("</text>\n");
    svg.append("<g transform=\"translate(0,").append(TITLE_HEIGHT).append(")\">\n");
    Layout layout = p.layout();
    svg.append("<g class=\"links\">\n");
    for (Layout.RoutedLink l : layout.links()) link(svg, l);
    svg.append("</g>\n<g class=\"boxes\">\n");
    for (Layout.PlacedBox b : layout.boxes()) box(svg, b);
    svg.append("</g>\n<g class=\"outlines\">\n");
    FeatureOutlines.writeOutlines(svg, layout, p.prefix());
    svg.append("</g>\n</g>\n</g>\n");
  }

  private static void link(StringBuilder svg, Layout.RoutedLink l) {
    boolean solid = l.link().style() == DiagramGraph.Style.ATOM;
    svg.append("<polyline class=\"link")
        .append(solid ? "" : " dim")
        .append("\" data-from=\"")
        .append(Xml.escape(l.link().from()))
        .append("\" data-to=\"")
        .append(Xml.escape(l.link().to()))
        .append("\" points=\"")
        .append(points(l.points()))
        .append("\" fill=\"none\" stroke=\"")
        .append(solid ? INK : DIM)
        .append("\" stroke-width=\"1.5\"")
        .append(solid ? "" : " stroke-dasharray=\"4 3\"")
        .append(" marker-end=\"url(#")
        .append(solid ? "arrow" : "arrow-dim")
        .append(")\"><title>")
        .append(Xml.escape(l.link().tooltip()))
        .append("</title></polyline>\n");
  }

  private static void box(StringBuilder svg, Layout.PlacedBox b) {
    DiagramGraph.Box box = b.box();
    String kind =
        switch (box.style()) {
          case ATOM -> "node";
          case COERCION -> "coercion";
          case GLOBAL -> "global";
          case TERMINAL -> "terminal";
        };
    boolean solid = box.style() == DiagramGraph.Style.ATOM;
    svg.append("<g class=\"")
        .append(kind)
        .append("\" data-key=\"")
        .append(Xml.escape(box.key()))
        .append('"')
        .append(solid ? "" : " opacity=\"0.75\"")
        .append(">\n<title>")
        .append(Xml.escape(box.tooltip()))
        .append("</title>\n");
    svg.append("<rect x=\"")
        .append(b.x())
        .append("\" y=\"")
        .append(b.y())
        .append("\" width=\"")
        .append(b.width())
        .append("\" height=\"")
        .append(b.height())
        .append("\" rx=\"")
        .append(
            box.style() == DiagramGraph.Style.GLOBAL || box.style() == DiagramGraph.Style.TERMINAL
                ? b.height() / 2
                : FeatureOutlines.RADIUS)
        .append("\" fill=\"")
        .append(solid ? "#f3f6fc" : "#f4f4f4")
        .append("\" stroke=\"")
        .append(solid ? INK : DIM)
        .append("\" stroke-width=\"1.5\"")
        .append(solid ? "" : " stroke-dasharray=\"4 3\"")
        .append("/>\n");
    int cx = b.x() + b.width() / 2;
    for (int i = 0; i < box.lines().size(); i++) {
      int baseline = b.y() + ElkLayouter.PADDING_Y + (i + 1) * ElkLayouter.LINE_HEIGHT - 4;
      svg.append("<text x=\"")
          .append(cx)
          .append("\" y=\"")
          .append(baseline)
          .append("\" text-anchor=\"middle\" fill=\"")
          .append(solid ? INK : "#5f6570")
          .append('"')
          .append(i == 0 ? " font-weight=\"bold\"" : "")
          .append('>')
          .append(Xml.escape(box.lines().get(i)))
          .append("</text>\n");
    }
    svg.append("</g>\n");
  }

  private static void legend(StringBuilder svg, List<String> features, boolean woven, int top) {
    svg.append("<g class=\"legend\" transform=\"translate(")
        .append(MARGIN)
        .append(',')
        .append(top)
        .append(")\">\n");
    for (int f = 0; f < features.size(); f++) {
      int y = f * LEGEND_ROW;
      svg.append("<rect x=\"0\" y=\"")
          .append(y + 2)
          .append("\" width=\"28\" height=\"12\" rx=\"4\"")
          .append(" fill=\"none\" stroke=\"")
          .append(FeatureOutlines.color(f))
          .append("\" stroke-width=\"")
          .append(FeatureOutlines.RING)
          .append("\"/>\n");
      svg.append("<text class=\"legend-feature\" x=\"38\" y=\"")
          .append(y + 12)
          .append("\" fill=\"")
          .append(INK)
          .append("\">")
          .append(Xml.escape(featureLegend(features, f)))
          .append("</text>\n");
    }
    if (woven) {
      int y = features.size() * LEGEND_ROW;
      svg.append("<rect x=\"0\" y=\"")
          .append(y + 2)
          .append("\" width=\"28\" height=\"12\" rx=\"4\"")
          .append(" fill=\"#f4f4f4\" stroke=\"")
          .append(DIM)
          .append("\" stroke-dasharray=\"4 3\" opacity=\"0.75\"/>\n");
      svg.append("<text x=\"38\" y=\"")
          .append(y + 12)
          .append("\" fill=\"")
          .append(INK)
          .append("\">")
          .append(Xml.escape(WOVEN_LEGEND))
          .append("</text>\n");
    }
    svg.append("</g>\n");
  }

  private static String featureLegend(List<String> features, int f) {
    return "feature " + features.get(f) + " (outline " + FeatureOutlines.offset(f) + " px out)";
  }

  /** Wide enough for the longest legend line. */
  private static int legendWidth(List<String> features, boolean woven) {
    int longest = woven ? WOVEN_LEGEND.length() : 0;
    for (int f = 0; f < features.size(); f++) {
      longest = Math.max(longest, featureLegend(features, f).length());
    }
    return MARGIN + 38 + (int) Math.ceil(longest * ElkLayouter.CHAR_WIDTH) + MARGIN;
  }

  private static void marker(StringBuilder svg, String id, String color) {
    svg.append("<marker id=\"")
        .append(id)
        .append("\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\"")
        .append(
            " markerWidth=\"7\" markerHeight=\"7\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"")
        .append(color)
        .append("\"/></marker>\n");
  }

  static String points(List<Layout.Point> points) {
    StringBuilder s = new StringBuilder();
    for (Layout.Point p : points) {
      if (s.length() > 0) s.append(' ');
      s.append(p.x()).append(',').append(p.y());
    }
    return s.toString();
  }
}
