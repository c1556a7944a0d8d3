package org.shadeweaver.diagram;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.eclipse.elk.alg.layered.options.LayeredOptions;
import org.eclipse.elk.alg.layered.options.OrderingStrategy;
import org.eclipse.elk.core.RecursiveGraphLayoutEngine;
import org.eclipse.elk.core.math.ElkPadding;
import org.eclipse.elk.core.options.CoreOptions;
import org.eclipse.elk.core.options.Direction;
import org.eclipse.elk.core.options.EdgeRouting;
import org.eclipse.elk.core.util.BasicProgressMonitor;
import org.eclipse.elk.graph.ElkBendPoint;
import org.eclipse.elk.graph.ElkEdge;
import org.eclipse.elk.graph.ElkEdgeSection;
import org.eclipse.elk.graph.ElkNode;
import org.eclipse.elk.graph.util.ElkGraphUtil;

/**
 * Lays a {@link DiagramGraph} out with the Eclipse Layout Kernel's layered algorithm (Sugiyama
 * style: layers top to bottom, inputs above what reads them, as the AST paper's Eclipse editor drew
 * its trees). Box sizes come from the text at a fixed monospace advance; the spacing leaves room
 * for the widest feature outline between two boxes. ELK's layered algorithm is deterministic for
 * one input (a fixed random seed, model order kept), and coordinates are rounded to whole pixels.
 */
final class ElkLayouter {
  /** Font size of box text, and the advance of one character of DejaVu Sans Mono at that size. */
  static final int FONT_SIZE = 12;

  static final double CHAR_WIDTH = 7.3;
  static final int LINE_HEIGHT = 16;
  static final int PADDING_X = 10;
  static final int PADDING_Y = 7;

  private final int outlineRoom;

  /** {@code outlineRoom}: the largest feature outline offset, in pixels. */
  ElkLayouter(int outlineRoom) {
    this.outlineRoom = outlineRoom;
  }

  Layout layout(DiagramGraph graph) {
    ElkNode root = ElkGraphUtil.createGraph();
    root.setProperty(CoreOptions.ALGORITHM, LayeredOptions.ALGORITHM_ID);
    root.setProperty(CoreOptions.DIRECTION, Direction.DOWN);
    root.setProperty(CoreOptions.EDGE_ROUTING, EdgeRouting.POLYLINE);
    root.setProperty(CoreOptions.RANDOM_SEED, 1);
    root.setProperty(
        LayeredOptions.CONSIDER_MODEL_ORDER_STRATEGY, OrderingStrategy.NODES_AND_EDGES);
    double gap = 2.0 * outlineRoom + 16;
    root.setProperty(CoreOptions.SPACING_NODE_NODE, gap);
    root.setProperty(LayeredOptions.SPACING_NODE_NODE_BETWEEN_LAYERS, gap + 8);
    root.setProperty(LayeredOptions.SPACING_EDGE_NODE_BETWEEN_LAYERS, 12.0);
    root.setProperty(CoreOptions.PADDING, new ElkPadding(outlineRoom + 6.0));

    Map<String, ElkNode> nodes = new LinkedHashMap<>();
    for (DiagramGraph.Box b : graph.boxes()) {
      ElkNode n = ElkGraphUtil.createNode(root);
      n.setIdentifier(b.key());
      n.setDimensions(width(b), height(b));
      nodes.put(b.key(), n);
    }
    List<ElkEdge> edges = new ArrayList<>();
    for (DiagramGraph.Link l : graph.links()) {
      edges.add(ElkGraphUtil.createSimpleEdge(nodes.get(l.from()), nodes.get(l.to())));
    }
    new RecursiveGraphLayoutEngine().layout(root, new BasicProgressMonitor());

    List<Layout.PlacedBox> placed = new ArrayList<>();
    for (DiagramGraph.Box b : graph.boxes()) {
      ElkNode n = nodes.get(b.key());
      placed.add(
          new Layout.PlacedBox(
              b, round(n.getX()), round(n.getY()), round(n.getWidth()), round(n.getHeight())));
    }
    List<Layout.RoutedLink> routed = new ArrayList<>();
    for (int i = 0; i < edges.size(); i++) {
      routed.add(new Layout.RoutedLink(graph.links().get(i), points(edges.get(i))));
    }
    return new Layout(graph, round(root.getWidth()), round(root.getHeight()), placed, routed);
  }

  /** The box width for its longest line. */
  static int width(DiagramGraph.Box b) {
    int longest = 0;
    for (String line : b.lines()) longest = Math.max(longest, line.length());
    return (int) Math.ceil(longest * CHAR_WIDTH) + 2 * PADDING_X;
  }

  static int height(DiagramGraph.Box b) {
    return b.lines().size() * LINE_HEIGHT + 2 * PADDING_Y;
  }

  private static List<Layout.Point> points(ElkEdge edge) {
    List<Layout.Point> points = new ArrayList<>();
    for (ElkEdgeSection s : edge.getSections()) {
      points.add(new Layout.Point(round(s.getStartX()), round(s.getStartY())));
      for (ElkBendPoint p : s.getBendPoints()) {
        points.add(new Layout.Point(round(p.getX()), round(p.getY())));
      }
      points.add(new Layout.Point(round(s.getEndX()), round(s.getEndY())));
    }
    return points;
  }

  private static int round(double v) {
    return (int) Math.round(v);
  }
}
