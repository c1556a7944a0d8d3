package org.shadeweaver.tree;

import java.util.ArrayList;
import java.util.List;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;

/**
 * An abstract shade tree: named atom uses joined by plain dependency arrows, grouped into features.
 * Read from a tree file by {@link TreeParser} or assembled in code with {@link #builder(String)}.
 *
 * @param output the node whose color is the shader's output, or null for the one sink
 */
public record ShadeTree(
    String name,
    String path,
    List<TreeNode> nodes,
    List<Arrow> arrows,
    List<Feature> features,
    Endpoint output) {
  public ShadeTree {
    nodes = List.copyOf(nodes);
    arrows = List.copyOf(arrows);
    features = List.copyOf(features);
  }

  public TreeNode node(String id) {
    for (TreeNode n : nodes) if (n.id().equals(id)) return n;
    return null;
  }

  public static Builder builder(String name) {
    return new Builder(name);
  }

  /** Assembles a tree in code; {@link #build()} checks its structure. */
  public static final class Builder {
    private final String name;
    private final Position here = Position.synthetic("builder");
    private final List<TreeNode> nodes = new ArrayList<>();
    private final List<Arrow> arrows = new ArrayList<>();
    private final List<Feature> features = new ArrayList<>();
    private Endpoint output;

    private Builder(String name) {
      this.name = name;
    }

    public Builder node(String id, String atom) {
      nodes.add(new TreeNode(id, atom, here));
      return this;
    }

    /**
     * A node whose globals are bound: {@code node("fill", "LightVector", Map.of("lightPos_w",
     * "fillPos"))} reads the uniform {@code fillPos} where the atom reads {@code lightPos_w}.
     */
    public Builder node(String id, String atom, java.util.Map<String, String> bindings) {
      List<TreeNode.Binding> list = new ArrayList<>();
      new java.util.TreeMap<>(bindings)
          .forEach((g, name) -> list.add(new TreeNode.Binding(g, name, null, here)));
      nodes.add(new TreeNode(id, atom, here, list));
      return this;
    }

    /** An arrow chain; each element is {@code id} or, at either end, {@code id.port}. */
    public Builder arrow(String... chain) {
      for (int i = 0; i + 1 < chain.length; i++) {
        arrows.add(new Arrow(endpoint(chain[i]), endpoint(chain[i + 1])));
      }
      return this;
    }

    public Builder feature(String featureName, String... ids) {
      List<Endpoint> members = new ArrayList<>();
      for (String id : ids) members.add(new Endpoint(id, null, here));
      features.add(new Feature(featureName, members, here));
      return this;
    }

    public Builder output(String id) {
      output = new Endpoint(id, null, here);
      return this;
    }

    private Endpoint endpoint(String text) {
      int dot = text.indexOf('.');
      return dot < 0
          ? new Endpoint(text, null, here)
          : new Endpoint(text.substring(0, dot), text.substring(dot + 1), here);
    }

    /** The tree; throws IllegalArgumentException listing every structural problem. */
    public ShadeTree build() {
      ShadeTree tree = new ShadeTree(name, "<builder>", nodes, arrows, features, output);
      Diagnostics diagnostics = new Diagnostics();
      TreeChecker.checkStructure(tree, diagnostics);
      if (diagnostics.hasErrors()) {
        StringBuilder message = new StringBuilder("malformed shade tree:");
        for (Diagnostic d : diagnostics.list()) message.append("\n  ").append(d.message());
        throw new IllegalArgumentException(message.toString());
      }
      return tree;
    }
  }
}
