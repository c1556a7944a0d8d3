package org.shadeweaver.diagram;

import java.util.ArrayList;
import java.util.List;

/**
 * Feature outlines by the AST paper's section 6 method (a variation on Raskar's): for each feature,
 * on a cleared off-screen layer, draw every node of the feature as a solid rounded rectangle {@code
 * f} pixels larger than the node and every arrow between two of its nodes as a line {@code 2f}
 * thick; then clear the interior by drawing the same shapes {@code f - 2} pixels larger with a
 * transparent fill, and composite what is left over the graph. {@code f} is a different small
 * integer per feature, so the outlines of a node shared by several features (Fresnel in bumpy
 * glass) nest instead of overlapping.
 *
 * <p>In SVG the off-screen layer is a {@code <mask>}: the outer shapes white, the inner shapes
 * black; a rectangle of the feature's colour drawn through it is the outline.
 */
final class FeatureOutlines {
  /** Corner radius of a node box; an outline at offset f has radius {@code RADIUS + f}. */
  static final int RADIUS = 6;

  /** Width of the outline ring: the outer shape at f, the cleared interior at f - 2. */
  static final int RING = 2;

  private static final String[] COLORS = {
    "#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"
  };

  private FeatureOutlines() {}

  /** The offset f of the feature at this declaration index: 6, 10, 14, ... pixels. */
  static int offset(int feature) {
    return 6 + 4 * feature;
  }

  /** The largest offset among {@code count} features (0 when there are none). */
  static int largestOffset(int count) {
    return count == 0 ? 0 : offset(count - 1);
  }

  /** The feature's colour, by declaration index. */
  static String color(int feature) {
    return COLORS[feature % COLORS.length];
  }

  /** The masks of every feature of the panel, for {@code <defs>}; ids start with {@code prefix}. */
  static void writeMasks(StringBuilder svg, Layout layout, String prefix) {
    int margin = largestOffset(layout.graph().features().size()) + RING;
    for (int f = 0; f < layout.graph().features().size(); f++) {
      svg.append("<mask id=\"")
          .append(maskId(prefix, f))
          .append("\" maskUnits=\"userSpaceOnUse\" x=\"")
          .append(-margin)
          .append("\" y=\"")
          .append(-margin)
          .append("\" width=\"")
          .append(layout.width() + 2 * margin)
          .append("\" height=\"")
          .append(layout.height() + 2 * margin)
          .append("\">\n");
      svg.append("<g fill=\"#fff\" stroke=\"#fff\">\n");
      shapes(svg, layout, f, offset(f));
      svg.append("</g>\n<g fill=\"#000\" stroke=\"#000\">\n");
      shapes(svg, layout, f, offset(f) - RING);
      svg.append("</g>\n</mask>\n");
    }
  }

  /** One element per feature, drawn through its mask: the outline itself. */
  static void writeOutlines(StringBuilder svg, Layout layout, String prefix) {
    int margin = largestOffset(layout.graph().features().size()) + RING;
    List<String> features = layout.graph().features();
    for (int f = 0; f < features.size(); f++) {
      svg.append("<rect class=\"feature-outline\" data-feature=\"")
          .append(Xml.escape(features.get(f)))
          .append("\" data-offset=\"")
          .append(offset(f))
          .append("\" x=\"")
          .append(-margin)
          .append("\" y=\"")
          .append(-margin)
          .append("\" width=\"")
          .append(layout.width() + 2 * margin)
          .append("\" height=\"")
          .append(layout.height() + 2 * margin)
          .append("\" fill=\"")
          .append(color(f))
          .append("\" mask=\"url(#")
          .append(maskId(prefix, f))
          .append(")\"><title>feature ")
          .append(Xml.escape(features.get(f)))
          .append("</title></rect>\n");
    }
  }

  /** The members of feature {@code f} grown by {@code grow}: rounded boxes and thick arrows. */
  private static void shapes(StringBuilder svg, Layout layout, int f, int grow) {
    List<String> members = new ArrayList<>();
    for (Layout.PlacedBox b : layout.boxes()) {
      if (!b.box().features().contains(f)) continue;
      members.add(b.box().key());
      svg.append("<rect x=\"")
          .append(b.x() - grow)
          .append("\" y=\"")
          .append(b.y() - grow)
          .append("\" width=\"")
          .append(b.width() + 2 * grow)
          .append("\" height=\"")
          .append(b.height() + 2 * grow)
          .append("\" rx=\"")
          .append(RADIUS + grow)
          .append("\" stroke=\"none\"/>\n");
    }
    for (Layout.RoutedLink l : layout.links()) {
      if (!members.contains(l.link().from()) || !members.contains(l.link().to())) continue;
      svg.append("<polyline points=\"")
          .append(SvgWriter.points(l.points()))
          .append("\" fill=\"none\" stroke-width=\"")
          .append(2 * grow)
          .append("\" stroke-linecap=\"round\" stroke-linejoin=\"round\"/>\n");
    }
  }

  private static String maskId(String prefix, int feature) {
    return prefix + "-feature-" + feature;
  }
}
