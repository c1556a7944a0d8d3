package org.shadeweaver.weave;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.GlobalKind;
import org.shadeweaver.atoms.Identifiers;
import org.shadeweaver.host.BodyHoister;
import org.shadeweaver.host.HostExpression;
import org.shadeweaver.program.WovenGlobal;
import org.shadeweaver.program.WovenNode;
import org.shadeweaver.types.SemanticType;
import org.shadeweaver.types.TypeRegistry;

/**
 * Moves the work of atom bodies on uniforms alone to the host (space-free paper, sections 2.3 and
 * 3.1): each host-computable part {@link BodyHoister} finds in a node's body becomes a derived
 * uniform, {@code diffuseColor_lightColor = diffuseColor * lightColor}, listed with its expression
 * in the interface and computed once per model by the application (the renderer evaluates it in
 * Java). The same expression in several nodes is one uniform. A param whose every use moved is no
 * longer linked, and a uniform nothing reads any more is no longer declared; the interface names it
 * among the host's inputs.
 */
final class HostWork {
  private HostWork() {}

  /** The stage after the move: its nodes and what it reads. */
  record Moved(List<WovenNode> nodes, List<WovenGlobal> reads) {}

  static Moved move(
      List<WovenNode> nodes, List<WovenGlobal> reads, TypeRegistry types, Set<String> taken) {
    Map<String, WovenGlobal> byName = new LinkedHashMap<>();
    for (WovenGlobal g : reads) byName.put(g.name(), g);
    Map<String, WovenGlobal> derived = new LinkedHashMap<>();
    Set<String> names = new HashSet<>(taken);
    names.addAll(byName.keySet());
    List<WovenNode> out = new ArrayList<>(nodes.size());
    for (WovenNode n : nodes) {
      out.add(n.role() == WovenNode.Role.ATOM ? moveNode(n, byName, derived, types, names) : n);
    }
    if (derived.isEmpty()) return new Moved(nodes, reads);
    // What the stage still reads: linked values and names in bodies.
    Set<String> read = new HashSet<>();
    for (WovenNode n : out) {
      for (WovenNode.Input in : n.inputs()) read.add(in.value());
      read.addAll(Identifiers.in(n.body()));
    }
    List<WovenGlobal> kept = new ArrayList<>();
    for (WovenGlobal g : reads) {
      boolean uniform = g.global().kind() == GlobalKind.UNIFORM && !g.type().isOpaque();
      if (!uniform || read.contains(g.name())) kept.add(g);
    }
    kept.addAll(derived.values());
    return new Moved(out, kept);
  }

  private static WovenNode moveNode(
      WovenNode n,
      Map<String, WovenGlobal> reads,
      Map<String, WovenGlobal> derived,
      TypeRegistry types,
      Set<String> names) {
    // The body's names of values that are the same for the whole model, and the uniform each is.
    Map<String, WovenGlobal> model = new HashMap<>();
    for (WovenNode.Input in : n.inputs()) {
      WovenGlobal g = reads.get(in.value());
      if (in.producer() == 0 && !in.opaque() && isPlainUniform(g)) model.put(in.local(), g);
    }
    // Looked up by the body's names, not by scanning every global the stage reads: a large tree
    // reads thousands.
    for (String id : Identifiers.in(n.body())) {
      WovenGlobal g = reads.get(id);
      if (isPlainUniform(g)) model.putIfAbsent(id, g);
    }
    if (model.isEmpty()) return n;
    Map<String, String> glsl = new HashMap<>();
    model.forEach((local, g) -> glsl.put(local, g.type().storage()));
    List<BodyHoister.Part> parts = BodyHoister.parts(n.body(), glsl);
    if (parts.isEmpty()) return n;
    Map<String, String> toGlobal = new HashMap<>();
    model.forEach((local, g) -> toGlobal.put(local, g.name()));
    StringBuilder body = new StringBuilder(n.body());
    String label = "node '" + n.treeId() + "' (" + n.atomName() + ")";
    for (int i = parts.size() - 1; i >= 0; i--) {
      BodyHoister.Part p = parts.get(i);
      String expression = HostExpression.print(p.node(), toGlobal);
      WovenGlobal u = derived.get(expression);
      if (u == null) {
        u = derivedUniform(p, expression, model, types, names, label);
        derived.put(expression, u);
      } else if (!u.requestedBy().contains(label)) {
        List<String> by = new ArrayList<>(u.requestedBy());
        by.add(label);
        u =
            new WovenGlobal(
                u.global(), u.type(), false, by, u.baseName(), u.bindings(), u.derivation());
        derived.put(expression, u);
      }
      body.replace(p.start(), p.end(), u.name());
    }
    String moved = body.toString();
    Set<String> left = Identifiers.in(moved);
    List<WovenNode.Input> inputs = new ArrayList<>();
    for (WovenNode.Input in : n.inputs()) {
      if (!model.containsKey(in.local()) || left.contains(in.local())) inputs.add(in);
    }
    return new WovenNode(
        n.id(),
        n.role(),
        n.atomName(),
        n.treeId(),
        n.stage(),
        n.features(),
        n.docs(),
        inputs,
        n.outputs(),
        moved,
        n.bodySource(),
        n.scoped(),
        n.coercion());
  }

  private static boolean isPlainUniform(WovenGlobal g) {
    return g != null
        && g.global().kind() == GlobalKind.UNIFORM
        && !g.type().isOpaque()
        && g.type().storage() != null;
  }

  private static WovenGlobal derivedUniform(
      BodyHoister.Part p,
      String expression,
      Map<String, WovenGlobal> model,
      TypeRegistry types,
      Set<String> names,
      String label) {
    Map<String, SemanticType> inputs = new LinkedHashMap<>();
    for (String local : HostExpression.names(p.node())) {
      WovenGlobal g = model.get(local);
      inputs.put(g.name(), g.type());
    }
    // The inputs' own type when they share one of the result's shape (a colour times a colour is
    // a colour), else the plain kind.
    Set<SemanticType> distinct = new HashSet<>(inputs.values());
    SemanticType only = distinct.size() == 1 ? distinct.iterator().next() : null;
    SemanticType type =
        only != null && p.glslType().equals(only.storage())
            ? only
            : types.parse(p.glslType().equals("float") ? "FLOAT" : "VEC" + p.glslType().charAt(3));
    String base = String.join("_", inputs.keySet()) + (inputs.size() == 1 ? "_host" : "");
    if (base.contains("__") || base.length() > 64) base = "hostUniform";
    String name = base;
    for (int k = 2; names.contains(name); k++) name = base + "_" + k;
    names.add(name);
    WovenGlobal first = model.values().iterator().next();
    Global global =
        new Global(
            name,
            GlobalKind.UNIFORM,
            type,
            expression + ", computed on the host",
            first.global().position());
    return new WovenGlobal(
        global,
        type,
        false,
        List.of(label),
        name,
        Map.of(),
        new WovenGlobal.Derivation(expression, List.of(), 0, inputs));
  }
}
