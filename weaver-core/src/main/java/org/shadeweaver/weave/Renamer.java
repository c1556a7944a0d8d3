package org.shadeweaver.weave;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.atoms.Routine;

/**
 * Alpha-renaming (AST paper, section 5.1): every param and return whose name is used by more than
 * one node, or clashes with a global, a routine or a reserved word, gets its node's id appended, in
 * every node that uses it; the others keep their names. Globals are never renamed. Bodies are
 * rewritten later, on identifier tokens only, from the names chosen here.
 */
public final class Renamer {
  private Renamer() {}

  /**
   * Claims globals and routines, then names the ports of {@code nodes} (tree nodes, in order).
   *
   * @param nodes the tree's nodes, in order
   * @param library the atoms, whose globals and routines keep their names
   * @param names the stage's allocator
   */
  public static void rename(List<ProgramNode> nodes, AtomLibrary library, NameAllocator names) {
    for (Atom a : library.atoms()) for (Global g : a.globals()) names.claim(g.name());
    for (Routine r : library.routines()) names.claim(r.name());
    // Port names per atom, found once: many nodes share an atom.
    Map<Atom, Set<String>> ports = new java.util.IdentityHashMap<>();
    Map<String, Integer> users = new HashMap<>();
    for (ProgramNode n : nodes) {
      for (String port : ports.computeIfAbsent(n.atom(), Renamer::portNames))
        users.merge(port, 1, Integer::sum);
    }
    // An unscoped body's locals live in main's scope, so no port may take their names.
    for (Atom a : ports.keySet()) {
      if (a.unscoped()) for (String id : a.bodyLocals()) names.claim(id);
    }
    for (ProgramNode n : nodes) nameNode(n, ports.get(n.atom()), names, users);
  }

  /** Names the ports of one node; a name used only here, and free, is kept. */
  static void nameNode(ProgramNode n, NameAllocator names, Map<String, Integer> users) {
    nameNode(n, portNames(n.atom()), names, users);
  }

  private static void nameNode(
      ProgramNode n, Set<String> ports, NameAllocator names, Map<String, Integer> users) {
    Set<String> avoid = n.atom().identifiers();
    String tag = String.valueOf(n.id());
    for (String port : ports) {
      boolean keep = users.getOrDefault(port, 1) == 1;
      n.setLocalName(port, names.newName(port, tag, keep, avoid));
    }
  }

  /** Param and return names of an atom, params first, in declaration order. */
  static Set<String> portNames(Atom atom) {
    Set<String> out = new java.util.LinkedHashSet<>();
    for (Port p : atom.params()) out.add(p.name());
    for (Port p : atom.returns()) out.add(p.name());
    return out;
  }
}
