package org.shadeweaver.diagram;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.shadeweaver.program.WovenGlobal;
import org.shadeweaver.program.WovenNode;
import org.shadeweaver.program.WovenProgram;
import org.shadeweaver.tree.Arrow;
import org.shadeweaver.tree.Endpoint;
import org.shadeweaver.tree.Feature;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeNode;

/**
 * What one panel of a diagram shows, before layout: boxes with their text, the links between them,
 * and the features (by declaration order) each box belongs to. Built either from the abstract tree
 * (its nodes and arrows) or from the woven program (the tree's nodes plus every coercion the weaver
 * inserted, joined by the links weaving chose).
 */
record DiagramGraph(List<Box> boxes, List<Link> links, List<String> features) {
  DiagramGraph {
    boxes = List.copyOf(boxes);
    links = List.copyOf(links);
    features = List.copyOf(features);
  }

  /**
   * How a box or link is drawn: a tree node, an inserted coercion, a global feeding one, or the
   * terminal that writes the stage output.
   */
  enum Style {
    ATOM,
    COERCION,
    GLOBAL,
    TERMINAL
  }

  /**
   * One box.
   *
   * @param key unique within the graph: {@code n:} and the tree id, {@code c:} or {@code t:} and
   *     the woven id (a coercion, the terminal), or {@code g:} and a global's name
   * @param lines its text, the first line the title
   * @param features indices into {@link DiagramGraph#features()}, ascending
   */
  record Box(String key, List<String> lines, Style style, List<Integer> features, String tooltip) {
    Box {
      lines = List.copyOf(lines);
      features = List.copyOf(features);
    }
  }

  /** An arrow from one box to another, by key; {@code tooltip} says what flows along it. */
  record Link(String from, String to, Style style, String tooltip) {}

  /** The abstract tree: its nodes, one link per pair of nodes with arrows, its features. */
  static DiagramGraph ofTree(ShadeTree tree) {
    List<String> features = featureNames(tree);
    List<Box> boxes = new ArrayList<>();
    for (TreeNode n : tree.nodes()) boxes.add(nodeBox(tree, n));
    Map<String, List<String>> arrows = new LinkedHashMap<>();
    for (Arrow a : tree.arrows()) {
      String pair = "n:" + a.from().node() + "\n" + "n:" + a.to().node();
      arrows.computeIfAbsent(pair, k -> new ArrayList<>()).add(a.from() + " -> " + a.to());
    }
    List<Link> links = new ArrayList<>();
    arrows.forEach(
        (pair, texts) -> {
          String[] ends = pair.split("\n", 2);
          links.add(new Link(ends[0], ends[1], Style.ATOM, String.join("\n", texts)));
        });
    return new DiagramGraph(boxes, links, features);
  }

  /**
   * The woven stage: the tree's nodes, every coercion node, every global a coercion reads, and the
   * terminal that writes the stage output; a link for each input that reads another node's output
   * (or a coerced global), labelled with the param, the value and its type.
   */
  static DiagramGraph ofProgram(ShadeTree tree, WovenProgram program) {
    List<String> features = featureNames(tree);
    Map<String, Box> boxes = new LinkedHashMap<>();
    for (TreeNode n : tree.nodes()) boxes.put("n:" + n.id(), nodeBox(tree, n));
    Map<Integer, String> keys = new LinkedHashMap<>();
    for (WovenNode n : program.nodes()) {
      if (n.role() == WovenNode.Role.ATOM) keys.put(n.id(), "n:" + n.treeId());
      if (n.role() == WovenNode.Role.COERCION) {
        keys.put(n.id(), "c:" + n.id());
        boxes.put("c:" + n.id(), coercionBox(n));
      }
      if (n.role() == WovenNode.Role.TERMINAL) {
        keys.put(n.id(), "t:" + n.id());
        boxes.put("t:" + n.id(), terminalBox(n));
      }
    }
    Map<String, Link> links = new LinkedHashMap<>();
    for (WovenNode n : program.nodes()) {
      String to = keys.get(n.id());
      if (to == null) continue;
      for (WovenNode.Input in : n.inputs()) {
        String from;
        Style style;
        if (in.producer() != 0) {
          from = keys.get(in.producer());
          style = from.startsWith("n:") && to.startsWith("n:") ? Style.ATOM : Style.COERCION;
        } else if (n.role() == WovenNode.Role.COERCION && !in.opaque()) {
          from = "g:" + in.value();
          style = Style.GLOBAL;
          boxes.computeIfAbsent(from, k -> globalBox(program, in));
        } else {
          continue;
        }
        String tooltip = in.param() + " <- " + in.value() + " : " + in.valueType();
        links.merge(
            from + "\n" + to,
            new Link(from, to, style, tooltip),
            (a, b) -> new Link(a.from(), a.to(), a.style(), a.tooltip() + "\n" + b.tooltip()));
      }
    }
    List<Link> linkList = new ArrayList<>(links.values());
    return new DiagramGraph(withCoercionFeatures(boxes, linkList), linkList, features);
  }

  /**
   * Puts a coercion into the features that both the node it coerces (followed up through other
   * coercions) and every node it feeds (followed down) belong to, so a coercion inserted between
   * two nodes of a feature is drawn inside that feature's outline.
   */
  private static List<Box> withCoercionFeatures(Map<String, Box> boxes, List<Link> links) {
    Map<String, String> source = new LinkedHashMap<>();
    Map<String, List<String>> targets = new LinkedHashMap<>();
    for (Link l : links) {
      source.put(l.to(), l.from());
      targets.computeIfAbsent(l.from(), k -> new ArrayList<>()).add(l.to());
    }
    List<Box> result = new ArrayList<>();
    for (Box b : boxes.values()) {
      if (b.style() != Style.COERCION) {
        result.add(b);
        continue;
      }
      java.util.Set<Integer> down = new java.util.TreeSet<>();
      downstream(b.key(), boxes, targets, down);
      String up = source.get(b.key());
      while (up != null && boxes.get(up).style() == Style.COERCION) up = source.get(up);
      List<Integer> in = new ArrayList<>();
      if (up != null) for (int f : boxes.get(up).features()) if (down.contains(f)) in.add(f);
      result.add(new Box(b.key(), b.lines(), b.style(), in, b.tooltip()));
    }
    return result;
  }

  private static void downstream(
      String key,
      Map<String, Box> boxes,
      Map<String, List<String>> targets,
      java.util.Set<Integer> into) {
    for (String t : targets.getOrDefault(key, List.of())) {
      Box b = boxes.get(t);
      if (b.style() == Style.COERCION) downstream(t, boxes, targets, into);
      else into.addAll(b.features());
    }
  }

  private static List<String> featureNames(ShadeTree tree) {
    return tree.features().stream().map(Feature::name).toList();
  }

  private static Box nodeBox(ShadeTree tree, TreeNode n) {
    List<Integer> in = new ArrayList<>();
    for (int i = 0; i < tree.features().size(); i++) {
      for (Endpoint e : tree.features().get(i).nodes()) {
        if (e.node().equals(n.id())) {
          in.add(i);
          break;
        }
      }
    }
    return new Box(
        "n:" + n.id(),
        List.of(n.id(), n.atom()),
        Style.ATOM,
        in,
        "node '" + n.id() + "' (" + n.atom() + ")");
  }

  private static Box coercionBox(WovenNode n) {
    WovenNode.Coercion c = n.coercion();
    return new Box(
        "c:" + n.id(),
        List.of(n.atomName(), c.from() + " -> " + c.to(), "cost " + c.cost()),
        Style.COERCION,
        List.of(),
        "coercion "
            + n.atomName()
            + " #"
            + n.id()
            + ": "
            + c.from()
            + " -> "
            + c.to()
            + " (cost "
            + c.cost()
            + ")");
  }

  private static Box terminalBox(WovenNode n) {
    List<String> lines = new ArrayList<>(List.of("output"));
    for (WovenNode.Input in : n.inputs()) lines.add(in.param() + " : " + in.type());
    return new Box(
        "t:" + n.id(), lines, Style.TERMINAL, List.of(), "the terminal: writes the stage output");
  }

  private static Box globalBox(WovenProgram program, WovenNode.Input in) {
    String kind = "global";
    for (WovenGlobal g : program.reads()) {
      if (g.name().equals(in.value())) kind = g.kind().directive();
    }
    return new Box(
        "g:" + in.value(),
        List.of(in.value(), kind + " " + in.valueType()),
        Style.GLOBAL,
        List.of(),
        kind + " " + in.value() + " : " + in.valueType());
  }
}
