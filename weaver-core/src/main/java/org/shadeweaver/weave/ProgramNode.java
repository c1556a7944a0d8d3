package org.shadeweaver.weave;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.search.CoercionPath;
import org.shadeweaver.tree.TreeNode;
import org.shadeweaver.types.SemanticType;

/**
 * One node of the woven program: a use of an atom from the tree, a coercion the weaver inserted, or
 * the terminal that writes the stage output. It owns its body's local names (after alpha-renaming),
 * the links of its inputs, the values of its returns, and the variable bindings of its types.
 */
final class ProgramNode {
  /** What put the node into the program. */
  enum Role {
    ATOM,
    COERCION,
    TERMINAL
  }

  private final int id;
  private final Role role;
  private final Atom atom;
  private final TreeNode treeNode;
  private final List<String> features;
  private final Map<String, String> localNames = new LinkedHashMap<>();
  private final Map<String, String> bindings = new HashMap<>();
  private final Map<String, SemanticType> instanceTypes = new HashMap<>();
  private final List<Link> links = new ArrayList<>();
  private final List<Value> outputs = new ArrayList<>();
  private CoercionPath.Step step;
  private final java.util.Set<String> writtenGlobals = new java.util.HashSet<>();

  ProgramNode(int id, Role role, Atom atom, TreeNode treeNode, List<String> features) {
    this.id = id;
    this.role = role;
    this.atom = atom;
    this.treeNode = treeNode;
    this.features = List.copyOf(features);
  }

  /** A node for one use of an atom in the tree; its returns become values. */
  static ProgramNode forAtom(int id, Atom atom, TreeNode treeNode, List<String> features) {
    ProgramNode n = new ProgramNode(id, Role.ATOM, atom, treeNode, features);
    for (Port r : atom.returns()) n.addOutput(Value.ofReturn(n, r.name(), r.type()));
    return n;
  }

  /** The node that writes the stage output from its one input. */
  static ProgramNode terminal(int id, Atom atom) {
    return new ProgramNode(id, Role.TERMINAL, atom, null, List.of());
  }

  int id() {
    return id;
  }

  Role role() {
    return role;
  }

  Atom atom() {
    return atom;
  }

  /** The tree node this came from; null for coercions and the terminal. */
  TreeNode treeNode() {
    return treeNode;
  }

  Stage stage() {
    return atom.stage();
  }

  /** The features (from the tree) this node belongs to, in feature order. */
  List<String> features() {
    return features;
  }

  /** The identifier that stands for {@code port} in the emitted body. */
  String localName(String port) {
    String name = localNames.get(port);
    if (name == null)
      throw new IllegalStateException("no local name for '" + port + "' in node " + id);
    return name;
  }

  void setLocalName(String port, String name) {
    localNames.put(port, name);
  }

  /** Makes a return write the global of that name directly (a vertex stage's varying). */
  void writeGlobal(String port, String global) {
    localNames.put(port, global);
    writtenGlobals.add(port);
  }

  /** True when a return writes a global directly (a vertex stage's varying). */
  boolean writesGlobals() {
    return !writtenGlobals.isEmpty();
  }

  /** The tree's binding of a global this node reads ({@code lightPos_w = fillPos}), or null. */
  TreeNode.Binding bindingOf(String global) {
    return role == Role.ATOM && treeNode != null ? treeNode.binding(global) : null;
  }

  /**
   * The body's renames: the ports' local names, and each bound global to the other global's name or
   * to its constant as GLSL (unless a port has that name).
   */
  Map<String, String> bodyRenames() {
    if (role != Role.ATOM || treeNode == null || treeNode.bindings().isEmpty()) return localNames;
    Map<String, String> out = new LinkedHashMap<>(localNames);
    for (TreeNode.Binding b : treeNode.bindings()) {
      if (!localNames.containsKey(b.global()))
        out.put(b.global(), b.name() != null ? b.name() : literal(b.constant()));
    }
    return out;
  }

  /** A constant as a GLSL expression: {@code 0.5}, {@code (-0.5)}, {@code vec3(1.0, 0.8, 0.6)}. */
  static String literal(List<Double> constant) {
    if (constant.size() == 1) {
      String n = TreeNode.Binding.number(constant.get(0));
      return n.startsWith("-") ? "(" + n + ")" : n;
    }
    StringBuilder s = new StringBuilder("vec").append(constant.size()).append('(');
    for (int i = 0; i < constant.size(); i++) {
      if (i > 0) s.append(", ");
      s.append(TreeNode.Binding.number(constant.get(i)));
    }
    return s.append(')').toString();
  }

  /** True when {@code value} is a return written straight into a global. */
  boolean writesGlobal(Value value) {
    return value.producer() == this && writtenGlobals.contains(portOf(value));
  }

  private String portOf(Value value) {
    int i = outputs.indexOf(value);
    return i < 0 ? null : atom.returns().get(i).name();
  }

  /** Port name to identifier, for rewriting the body. */
  Map<String, String> localNames() {
    return localNames;
  }

  /** The type of a port in this node: declared, with its variables bound, or as coerced. */
  SemanticType typeOf(Port port) {
    SemanticType t = instanceTypes.get(port.name());
    return t != null ? t : port.type().bind(bindings);
  }

  void setType(Port port, SemanticType type) {
    instanceTypes.put(port.name(), type);
  }

  void bind(String variable, String code) {
    bindings.putIfAbsent(variable, code);
    for (int i = 0; i < outputs.size(); i++) {
      outputs.get(i).setType(typeOf(atom.returns().get(i)));
    }
  }

  Map<String, String> bindings() {
    return bindings;
  }

  void addLink(Link link) {
    links.add(link);
  }

  List<Link> links() {
    return links;
  }

  void addOutput(Value value) {
    outputs.add(value);
  }

  /** The values of the returns, in declaration order. */
  List<Value> outputs() {
    return outputs;
  }

  /** For a coercion node: the step of the path it implements (its result type and cost). */
  CoercionPath.Step step() {
    return step;
  }

  void setStep(CoercionPath.Step step) {
    this.step = step;
  }

  /** A short label for comments and the interface: {@code node 'refl' (Reflect)}. */
  String label() {
    return switch (role) {
      case ATOM -> "node '" + treeNode.id() + "' (" + atom.name() + ")";
      case COERCION -> "coercion " + atom.name() + " #" + id;
      case TERMINAL -> "terminal";
    };
  }
}
