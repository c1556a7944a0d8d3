package org.shadeweaver.diagram;

import java.util.List;

/**
 * A laid-out panel, in whole pixels so the SVG text is the same on every machine: each box's
 * rectangle and each link's polyline (from the source box's border to the target's).
 */
record Layout(
    DiagramGraph graph, int width, int height, List<PlacedBox> boxes, List<RoutedLink> links) {
  Layout {
    boxes = List.copyOf(boxes);
    links = List.copyOf(links);
  }

  record Point(int x, int y) {}

  record PlacedBox(DiagramGraph.Box box, int x, int y, int width, int height) {}

  record RoutedLink(DiagramGraph.Link link, List<Point> points) {
    RoutedLink {
      points = List.copyOf(points);
    }
  }

  /** The placed box of that key, or null. */
  PlacedBox box(String key) {
    for (PlacedBox b : boxes) if (b.box().key().equals(key)) return b;
    return null;
  }
}
