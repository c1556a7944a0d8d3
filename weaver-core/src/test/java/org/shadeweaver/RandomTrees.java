package org.shadeweaver;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Port;

/**
 * Random well-formed trees over a library's atoms, as tree-file text: each node takes arrows from a
 * few earlier nodes (so the graph is a DAG), and every sink feeds a final color node, so the tree
 * has one output that makes a color. Deterministic for a seed.
 */
public final class RandomTrees {
  private RandomTrees() {}

  /** A tree of {@code size} nodes; parents come from the {@code window} nodes before each. */
  public static String generate(AtomLibrary library, long seed, int size, int window) {
    Random random = new Random(seed);
    List<Atom> atoms = new ArrayList<>();
    List<Atom> colors = new ArrayList<>();
    for (Atom a : library.atoms()) {
      if (a.isCoercion() || a.stage() != org.shadeweaver.atoms.Stage.FRAGMENT) continue;
      atoms.add(a);
      for (Port r : a.returns()) if (r.type().toString().equals("VEC4_RGB")) colors.add(a);
    }
    StringBuilder out = new StringBuilder("shader \"random " + seed + "\"\n");
    int n = Math.max(1, size);
    boolean[] hasChild = new boolean[n];
    StringBuilder arrows = new StringBuilder();
    for (int i = 0; i < n; i++) {
      Atom atom =
          i == n - 1
              ? colors.get(random.nextInt(colors.size()))
              : atoms.get(random.nextInt(atoms.size()));
      out.append("node n").append(i).append(" = \"").append(atom.name()).append("\"\n");
      if (i == 0) continue;
      int parents = random.nextInt(3);
      for (int k = 0; k < parents; k++) {
        int p = Math.max(0, i - 1 - random.nextInt(Math.min(window, i)));
        arrows.append('n').append(p).append(" -> n").append(i).append('\n');
        hasChild[p] = true;
      }
    }
    for (int i = 0; i < n - 1; i++) {
      if (!hasChild[i]) arrows.append('n').append(i).append(" -> n").append(n - 1).append('\n');
    }
    out.append(arrows).append("output n").append(n - 1).append('\n');
    return out.toString();
  }
}
