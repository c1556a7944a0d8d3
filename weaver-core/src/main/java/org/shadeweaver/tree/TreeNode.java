package org.shadeweaver.tree;

import java.util.List;
import org.shadeweaver.source.Position;

/**
 * {@code node id = Atom}: one use of an atom in a tree, optionally with its globals bound per node:
 * {@code node fill = LightVector(lightPos_w = fillPos)} reads the uniform {@code fillPos} where the
 * atom reads {@code lightPos_w}, so two lights need no copied atoms.
 *
 * @param id the node's name in the tree, unique in it
 * @param atom the name of the atom the node uses
 * @param position where the node is declared
 * @param bindings the node's globals bound to other names or constants, in the order written
 */
public record TreeNode(String id, String atom, Position position, List<Binding> bindings) {
  /**
   * Checks that the node is complete.
   *
   * @param id the node's name in the tree, unique in it
   * @param atom the name of the atom the node uses
   * @param position where the node is declared
   * @param bindings the node's bindings (null for none)
   */
  public TreeNode {
    if (id == null || atom == null || position == null) throw new IllegalArgumentException();
    bindings = bindings == null ? List.of() : List.copyOf(bindings);
  }

  /**
   * A node without bindings.
   *
   * @param id the node's name in the tree, unique in it
   * @param atom the name of the atom the node uses
   * @param position where the node is declared
   */
  public TreeNode(String id, String atom, Position position) {
    this(id, atom, position, List.of());
  }

  /**
   * The binding of one global.
   *
   * @param global a global the atom reads
   * @return the node's binding of it, or null
   */
  public Binding binding(String global) {
    for (Binding b : bindings) if (b.global().equals(global)) return b;
    return null;
  }

  /**
   * {@code global = name} (another global of the same kind and type) or {@code global = constant}
   * (a number, or a parenthesized list of numbers for a vector: {@code (1, 0.8, 0.6)}).
   *
   * @param global the global the atom reads
   * @param name the global read instead, or null for a constant
   * @param constant the components of the constant, or null for a name
   * @param position where the binding is written
   */
  public record Binding(String global, String name, List<Double> constant, Position position) {
    /**
     * Checks that the binding names a global and either a name or a constant.
     *
     * @param global the global the atom reads
     * @param name the global read instead, or null
     * @param constant the constant's components, or null
     * @param position where the binding is written
     */
    public Binding {
      if (global == null || position == null || (name == null) == (constant == null)) {
        throw new IllegalArgumentException("a binding has a global and a name or a constant");
      }
      if (constant != null) constant = List.copyOf(constant);
    }

    /** As written in a tree file: {@code lightPos_w = fillPos}. */
    @Override
    public String toString() {
      if (name != null) return global + " = " + name;
      StringBuilder s = new StringBuilder(global).append(" = ");
      if (constant.size() == 1) return s.append(number(constant.get(0))).toString();
      s.append('(');
      for (int i = 0; i < constant.size(); i++) {
        if (i > 0) s.append(", ");
        s.append(number(constant.get(i)));
      }
      return s.append(')').toString();
    }

    /**
     * A GLSL float literal: {@code 1.0}, {@code 0.25}, {@code 1.0e-6}.
     *
     * @param v the number
     * @return its literal
     */
    public static String number(double v) {
      String s = Double.toString(v);
      return s.replace("E", "e");
    }
  }
}
