package org.shadeweaver.weave;

import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.GlobalKind;
import org.shadeweaver.atoms.Identifiers;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.atoms.Routine;
import org.shadeweaver.program.LinkDecision;
import org.shadeweaver.program.WovenGlobal;
import org.shadeweaver.program.WovenNode;
import org.shadeweaver.program.WovenProgram;

/**
 * Puts the matched nodes in emission order, rewrites each body with its node's names, gathers the
 * globals, routines and structs the program reads (so that only those are emitted), and freezes the
 * result into a {@link WovenProgram}. Coercions of a global come first in main, coercions of a
 * node's return right after that node.
 */
final class ProgramAssembler {
  private ProgramAssembler() {}

  static WovenProgram assemble(
      StageSpec spec,
      List<ProgramNode> sorted,
      InputMatcher.Matched matched,
      List<LinkDecision> decisions,
      AtomLibrary library) {
    List<ProgramNode> order = new ArrayList<>();
    for (Value g : matched.globals().values()) addProducts(g, order);
    for (ProgramNode n : sorted) {
      // A node whose outputs nothing reads is left out, with the uniforms only it reads.
      if (matched.dead().contains(n)) continue;
      order.add(n);
      for (Value v : n.outputs()) addProducts(v, order);
    }
    Map<String, Value> used = new LinkedHashMap<>();
    Set<Routine> routines = new LinkedHashSet<>();
    Set<Routine> visiting = new java.util.HashSet<>();
    for (ProgramNode n : order) {
      for (Link l : n.links()) {
        Value root = l.value().root();
        if (root.global() != null) used.putIfAbsent(root.global().name(), root);
      }
      for (String id : n.atom().identifiers()) {
        // Ports are locals (or, for samplers, already linked above); the rest may be globals.
        if (n.localNames().containsKey(id)) continue;
        Global g = n.atom().global(id);
        if (g == null) g = library.global(id);
        if (g == null) continue;
        org.shadeweaver.tree.TreeNode.Binding b = n.bindingOf(id);
        if (b != null && b.name() == null) continue; // a constant, written into the body
        if (b != null) {
          Global other = library.global(b.name());
          g =
              other != null
                  ? other
                  : new Global(b.name(), g.kind(), g.type(), g.doc(), b.position());
          id = b.name();
        }
        if (used.containsKey(id)) continue;
        Value known = matched.globals().get(id);
        used.put(id, known != null ? known : Value.ofGlobal(g, false, spec.readType()));
      }
      for (String s : n.atom().structs())
        addRoutine(library.routine(s), library, routines, visiting);
      for (String r : n.atom().routines())
        addRoutine(library.routine(r), library, routines, visiting);
    }
    Map<String, List<String>> requesters = requesters(order, used.keySet());
    List<WovenGlobal> reads = new ArrayList<>();
    for (Value g : used.values()) {
      InputMatcher.Instance instance = matched.instances().get(g.name());
      List<String> by = requesters.getOrDefault(g.name(), List.of());
      InputMatcher.Derivation d = matched.derivations().get(g.name());
      WovenGlobal.Derivation derivation =
          d == null
              ? null
              : new WovenGlobal.Derivation(
                  d.source(), d.coercions(), d.cost(), Map.of(d.source(), d.sourceType()));
      reads.add(
          instance != null
              ? new WovenGlobal(
                  g.global(), g.type(), false, by, instance.base(), instance.bindings(), null)
              : new WovenGlobal(
                  g.global(), g.type(), g.isIntroduced(), by, g.name(), Map.of(), derivation));
    }
    List<WovenNode> nodes = new ArrayList<>(order.size());
    Map<Atom, Identifiers.Tokens> bodies = new IdentityHashMap<>();
    for (ProgramNode n : order) {
      Identifiers.Tokens body =
          bodies.computeIfAbsent(n.atom(), a -> Identifiers.Tokens.of(a.body()));
      nodes.add(freeze(n, spec, body));
    }
    // Fragment work only: the fragment stage runs per pixel, and a GL program shares one namespace
    // of uniforms between its stages, so the new names are kept clear of every global the
    // library declares, in either stage.
    List<String> identifiers = identifiers(order, routines);
    if (spec.hoistUniforms() && spec.stage() == org.shadeweaver.atoms.Stage.FRAGMENT) {
      Set<String> taken = new java.util.HashSet<>(identifiers);
      for (ProgramNode n : order) taken.addAll(n.localNames().values());
      for (Atom a : library.atoms()) for (Global g : a.globals()) taken.add(g.name());
      HostWork.Moved moved = HostWork.move(nodes, reads, library.types(), taken);
      nodes = moved.nodes();
      reads = moved.reads();
    }
    String color = sorted.get(sorted.size() - 1).links().get(0).value().name();
    return new WovenProgram(
        spec.shaderName(),
        spec.treePath(),
        spec.stage(),
        nodes,
        reads,
        written(order),
        new ArrayList<>(routines),
        color,
        identifiers,
        decisions);
  }

  /** A vertex stage writes its varyings: they are outputs, declared apart from what it reads. */
  private static List<WovenGlobal> written(List<ProgramNode> order) {
    List<WovenGlobal> out = new ArrayList<>();
    for (ProgramNode n : order) {
      for (int i = 0; i < n.outputs().size(); i++) {
        Value v = n.outputs().get(i);
        if (!n.writesGlobal(v)) continue;
        Port r = n.atom().returns().get(i);
        Global varying = new Global(v.name(), GlobalKind.VARYING, r.type(), r.doc(), r.position());
        out.add(WovenGlobal.of(varying, v.type(), false, List.of(n.label())));
      }
    }
    return out;
  }

  private static WovenNode freeze(ProgramNode n, StageSpec spec, Identifiers.Tokens body) {
    List<WovenNode.Input> inputs = new ArrayList<>();
    for (Link l : n.links()) {
      Port p = l.param();
      Value v = l.value();
      String local = n.role() == ProgramNode.Role.TERMINAL ? null : n.localName(p.name());
      inputs.add(
          new WovenNode.Input(
              p.name(),
              local,
              n.typeOf(p),
              v.name(),
              v.type(),
              v.producer() == null ? 0 : v.producer().id(),
              l.source(),
              p.type().isOpaque()));
    }
    List<WovenNode.Output> outputs = new ArrayList<>();
    for (int i = 0; i < n.atom().returns().size(); i++) {
      Port r = n.atom().returns().get(i);
      outputs.add(
          new WovenNode.Output(
              r.name(), n.localName(r.name()), n.typeOf(r), n.writesGlobal(n.outputs().get(i))));
    }
    WovenNode.Coercion coercion = null;
    if (n.role() == ProgramNode.Role.COERCION) {
      coercion =
          new WovenNode.Coercion(
              n.typeOf(n.atom().params().get(0)), n.step().result(), n.step().cost());
    }
    WovenNode.Role role = WovenNode.Role.valueOf(n.role().name());
    return new WovenNode(
        n.id(),
        role,
        n.atom().name(),
        n.treeNode() == null || role != WovenNode.Role.ATOM ? null : n.treeNode().id(),
        spec.stage(),
        n.features(),
        n.atom().docs(),
        inputs,
        outputs,
        body.rename(n.bodyRenames()),
        n.atom().bodySource(),
        !n.atom().unscoped(),
        coercion);
  }

  /** For each global, the nodes that link it or read it in their bodies, in emission order. */
  private static Map<String, List<String>> requesters(List<ProgramNode> order, Set<String> names) {
    Map<String, Set<String>> found = new HashMap<>();
    for (ProgramNode n : order) {
      Set<String> read = new LinkedHashSet<>();
      for (Link l : n.links()) {
        if (l.value().root().global() != null) read.add(l.value().root().name());
      }
      for (String id : n.atom().identifiers()) {
        if (n.localNames().containsKey(id)) continue;
        org.shadeweaver.tree.TreeNode.Binding b = n.bindingOf(id);
        String name = b == null ? id : b.name();
        if (name != null && names.contains(name)) read.add(name);
      }
      String label = n.label();
      for (String id : read) found.computeIfAbsent(id, k -> new LinkedHashSet<>()).add(label);
    }
    Map<String, List<String>> out = new HashMap<>();
    found.forEach((k, v) -> out.put(k, List.copyOf(v)));
    return out;
  }

  /** Every body identifier, each atom counted once, then the routines'. */
  private static List<String> identifiers(List<ProgramNode> order, Set<Routine> routines) {
    Set<String> ids = new LinkedHashSet<>();
    Set<Atom> atoms = Collections.newSetFromMap(new IdentityHashMap<>());
    for (ProgramNode n : order) if (atoms.add(n.atom())) ids.addAll(n.atom().identifiers());
    for (Routine r : routines) ids.addAll(Identifiers.in(r.body()));
    return new ArrayList<>(ids);
  }

  private static void addProducts(Value root, List<ProgramNode> order) {
    for (Value p : root.products()) order.add(p.producer());
  }

  /** Adds a routine after everything it uses; a use cycle is cut where it closes. */
  private static void addRoutine(
      Routine r, AtomLibrary library, Set<Routine> out, Set<Routine> visiting) {
    if (r == null || out.contains(r) || !visiting.add(r)) return;
    for (String s : r.structs()) addRoutine(library.routine(s), library, out, visiting);
    for (String d : r.routines()) addRoutine(library.routine(d), library, out, visiting);
    out.add(r);
  }
}
