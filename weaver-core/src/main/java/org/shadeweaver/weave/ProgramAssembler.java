package org.shadeweaver.weave;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.Identifiers;
import org.shadeweaver.atoms.Routine;
import org.shadeweaver.atoms.Stage;

/**
 * Puts the matched nodes in emission order, rewrites each body with its node's names, and
 * gathers the globals, routines and structs the program reads, so that only those are emitted.
 * Coercions of a global come first in main, coercions of a node's return right after that node.
 */
public final class ProgramAssembler {
  private ProgramAssembler() {}

  public static WovenProgram assemble(String shaderName, String treePath, Stage stage,
      List<ProgramNode> sorted, InputMatcher.Matched matched, AtomLibrary library,
      java.util.function.Function<Global, org.shadeweaver.types.SemanticType> readType) {
    List<ProgramNode> order = new ArrayList<>();
    for (Value g : matched.globals().values()) addProducts(g, order);
    for (ProgramNode n : sorted) {
      order.add(n);
      for (Value v : n.outputs()) addProducts(v, order);
    }
    Map<String, Value> used = new LinkedHashMap<>();
    Set<Routine> routines = new LinkedHashSet<>();
    Set<Routine> visiting = new java.util.HashSet<>();
    for (ProgramNode n : order) {
      n.setBody(Identifiers.rename(n.atom().body(), n.localNames()));
      for (Link l : n.links()) {
        Value root = l.value().root();
        if (root.global() != null) used.putIfAbsent(root.global().name(), root);
      }
      for (String id : n.atom().identifiers()) {
        // Ports are locals (or, for samplers, already linked above); the rest may be globals.
        if (used.containsKey(id) || n.localNames().containsKey(id)) continue;
        Global g = n.atom().global(id);
        if (g == null) g = library.global(id);
        if (g == null) continue;
        Value known = matched.globals().get(id);
        used.put(id, known != null ? known : Value.ofGlobal(g, false, readType));
      }
      for (String s : n.atom().structs()) addRoutine(library.routine(s), library, routines, visiting);
      for (String r : n.atom().routines()) addRoutine(library.routine(r), library, routines, visiting);
    }
    // A vertex stage writes its varyings: they are outputs, declared apart from what it reads.
    List<Value> written = new ArrayList<>();
    for (ProgramNode n : order) {
      for (Value v : n.outputs()) if (n.writesGlobal(v)) written.add(v);
    }
    return new WovenProgram(shaderName, treePath, stage, order, new ArrayList<>(used.values()),
        written, new ArrayList<>(routines));
  }

  private static void addProducts(Value root, List<ProgramNode> order) {
    for (Value p : root.products()) order.add(p.producer());
  }

  /** Adds a routine after everything it uses; a use cycle is cut where it closes. */
  private static void addRoutine(Routine r, AtomLibrary library, Set<Routine> out,
      Set<Routine> visiting) {
    if (r == null || out.contains(r) || !visiting.add(r)) return;
    for (String s : r.structs()) addRoutine(library.routine(s), library, out, visiting);
    for (String d : r.routines()) addRoutine(library.routine(d), library, out, visiting);
    out.add(r);
  }
}
