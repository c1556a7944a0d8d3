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
 * @param name the shader's name, from its {@code shader} statement, written into the woven header
 * @param path the tree file's path, or {@code <builder>} for a tree built in code
 * @param nodes the nodes, in declaration order (imports in their place)
 * @param arrows the arrows, one per link of a chain
 * @param features the features, in declaration order
 */
public record ShadeTree(
    String name,
    String path,
    List<TreeNode> nodes,
    List<Arrow> arrows,
    List<Feature> features,
    Endpoint output) {
  /**
   * Copies the lists, so a tree cannot change once built.
   *
   * @param name the shader's name
   * @param path the tree file's path
   * @param nodes the nodes
   * @param arrows the arrows
   * @param features the features
   * @param output the output node, or null
   */
  public ShadeTree {
    nodes = List.copyOf(nodes);
    arrows = List.copyOf(arrows);
    features = List.copyOf(features);
  }

  /**
   * {@return the node of that id, or null}
   *
   * @param id a node's id, prefixed for imported nodes ({@code p.normals})
   */
  public TreeNode node(String id) {
    for (TreeNode n : nodes) if (n.id().equals(id)) return n;
    return null;
  }

  /**
   * {@return a builder for a tree assembled in code}
   *
   * @param name the shader's name
   */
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

    /**
     * Adds {@code node id = atom}.
     *
     * @param id the node's id
     * @param atom the atom's name
     * @return this builder
     */
    public Builder node(String id, String atom) {
      nodes.add(new TreeNode(id, atom, here));
      return this;
    }

    /**
     * A node whose globals are bound: {@code node("fill", "LightVector", Map.of("lightPos_w",
     * "fillPos"))} reads the uniform {@code fillPos} where the atom reads {@code lightPos_w}.
     *
     * @param id the node's name in the tree
     * @param atom the name of the atom the node uses
     * @param bindings each global the node reads, to the name it reads instead
     * @return this builder
     */
    public Builder node(String id, String atom, java.util.Map<String, String> bindings) {
      List<TreeNode.Binding> list = new ArrayList<>();
      new java.util.TreeMap<>(bindings)
          .forEach((g, name) -> list.add(new TreeNode.Binding(g, name, null, here)));
      nodes.add(new TreeNode(id, atom, here, list));
      return this;
    }

    /**
     * An arrow chain; each element is {@code id} or, at either end, {@code id.port}.
     *
     * @param chain two or more ends, in arrow order
     * @return this builder
     */
    public Builder arrow(String... chain) {
      for (int i = 0; i + 1 < chain.length; i++) {
        arrows.add(new Arrow(endpoint(chain[i]), endpoint(chain[i + 1])));
      }
      return this;
    }

    /**
     * Adds {@code feature "featureName" { ids }}.
     *
     * @param featureName the feature's name
     * @param ids its nodes
     * @return this builder
     */
    public Builder feature(String featureName, String... ids) {
      List<Endpoint> members = new ArrayList<>();
      for (String id : ids) members.add(new Endpoint(id, null, here));
      features.add(new Feature(featureName, members, here));
      return this;
    }

    /**
     * Names the output node, which a tree with one sink does not need.
     *
     * @param id the output node's id
     * @return this builder
     */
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

    /**
     * The tree; throws IllegalArgumentException listing every structural problem.
     *
     * @return the tree, structurally sound
     */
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
