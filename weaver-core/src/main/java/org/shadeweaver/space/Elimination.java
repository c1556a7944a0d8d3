package org.shadeweaver.space;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

/**
 * Exact minimization of a sum of factors by variable elimination (dynamic programming over an
 * elimination order, min-degree first): eliminating a variable replaces the factors that hold it by
 * one over its neighbours, holding the best value of the variable for each of their values. The
 * work is linear in the number of variables and exponential only in the largest factor made, which
 * stays small for shade trees (a node links to a few parents). Past {@link #MAX_SCOPE} variables in
 * one factor, it falls back to iterated conditional modes from the unary optimum, which is no
 * longer guaranteed optimal; {@link Result#exact} says which happened. A cost that is null means
 * "impossible" (no coercion path) and loses to every cost.
 */
final class Elimination {
  static final int MAX_SCOPE = 6;

  record Result(int[] assignment, Cost cost, boolean exact) {}

  private Elimination() {}

  static Result minimize(int[] sizes, List<Factor> factors, CostOrder order) {
    int n = sizes.length;
    // Factors by variable, and the interaction graph, kept current as variables go.
    List<Set<Factor>> byVariable = new ArrayList<>(n);
    List<Set<Integer>> neighbours = new ArrayList<>(n);
    for (int v = 0; v < n; v++) {
      byVariable.add(new LinkedHashSet<>());
      neighbours.add(new TreeSet<>());
    }
    List<Factor> constants = new ArrayList<>();
    for (Factor f : factors) {
      if (f.scope().length == 0) constants.add(f);
      for (int v : f.scope()) {
        byVariable.get(v).add(f);
        for (int w : f.scope()) if (w != v) neighbours.get(v).add(w);
      }
    }
    // Min-degree order: a set ordered by (degree, variable), updated as edges fill in.
    TreeSet<long[]> ready =
        new TreeSet<>((a, b) -> a[0] != b[0] ? Long.compare(a[0], b[0]) : Long.compare(a[1], b[1]));
    long[][] keys = new long[n][];
    for (int v = 0; v < n; v++) {
      keys[v] = new long[] {neighbours.get(v).size(), v};
      ready.add(keys[v]);
    }
    List<Choice> choices = new ArrayList<>(n);
    int[] scratch = new int[n];
    while (!ready.isEmpty()) {
      int x = (int) ready.pollFirst()[1];
      Set<Integer> scope = neighbours.get(x);
      if (scope.size() > MAX_SCOPE) return localSearch(sizes, factors, order);
      Factor[] touching = byVariable.get(x).toArray(new Factor[0]);
      int[] rest = new int[scope.size()];
      int r = 0;
      for (int v : scope) rest[r++] = v;
      Choice choice = eliminate(x, rest, touching, sizes, order, scratch);
      for (Factor f : touching) for (int v : f.scope()) if (v != x) byVariable.get(v).remove(f);
      for (int v : rest) {
        ready.remove(keys[v]);
        byVariable.get(v).add(choice.left());
        neighbours.get(v).remove(x);
        for (int w : rest) if (w != v) neighbours.get(v).add(w);
        keys[v] = new long[] {neighbours.get(v).size(), v};
        ready.add(keys[v]);
      }
      if (rest.length == 0) constants.add(choice.left());
      choices.add(choice);
    }
    Cost total = Cost.ZERO;
    for (Factor f : constants) total = add(total, f.table()[0]);
    int[] assignment = new int[n];
    for (int i = choices.size() - 1; i >= 0; i--) {
      Choice c = choices.get(i);
      int index = 0;
      for (int v : c.rest()) index = index * sizes[v] + assignment[v];
      assignment[c.variable()] = c.values()[index];
    }
    return new Result(assignment, total, true);
  }

  /**
   * What eliminating {@code variable} left: the factor over {@code rest} of the best sum, and the
   * best value of the variable for each entry of it (the lowest value among equals).
   */
  private record Choice(int variable, int[] rest, Factor left, int[] values) {}

  /** The same sum with every variable's one-variable factors added into one. */
  static List<Factor> mergeUnary(int[] sizes, List<Factor> factors) {
    Cost[][] unary = new Cost[sizes.length][];
    List<Factor> out = new ArrayList<>();
    for (Factor f : factors) {
      if (f.scope().length != 1) {
        out.add(f);
        continue;
      }
      int v = f.scope()[0];
      if (unary[v] == null) {
        unary[v] = f.table().clone();
      } else {
        for (int i = 0; i < sizes[v]; i++) unary[v][i] = add(unary[v][i], f.table()[i]);
      }
    }
    for (int v = 0; v < sizes.length; v++) {
      if (unary[v] != null) out.add(new Factor(new int[] {v}, unary[v]));
    }
    return out;
  }

  /** Minimizes out {@code x}: the sum of {@code touching} at each value, the best kept. */
  private static Choice eliminate(
      int x, int[] rest, Factor[] touching, int[] sizes, CostOrder order, int[] assignment) {
    int entries = Factor.entries(rest, sizes);
    Cost[] best = new Cost[entries];
    int[] arg = new int[entries];
    for (int e = 0; e < entries; e++) {
      int rem = e;
      for (int i = rest.length - 1; i >= 0; i--) {
        int v = rest[i];
        assignment[v] = rem % sizes[v];
        rem /= sizes[v];
      }
      for (int value = 0; value < sizes[x]; value++) {
        assignment[x] = value;
        // Summed in longs, one Cost made per candidate: this is the search's inner loop.
        long pixel = 0;
        long vertex = 0;
        long model = 0;
        boolean possible = true;
        for (Factor f : touching) {
          Cost c = f.at(assignment, sizes);
          if (c == null) {
            possible = false;
            break;
          }
          pixel += c.pixel();
          vertex += c.vertex();
          model += c.model();
        }
        if (!possible) continue;
        Cost sum = new Cost(pixel, vertex, model);
        if (better(sum, best[e], order)) {
          best[e] = sum;
          arg[e] = value;
        }
      }
    }
    return new Choice(x, rest, new Factor(rest, best), arg);
  }

  /** Iterated conditional modes: each variable in turn takes its best value given the others. */
  private static Result localSearch(int[] sizes, List<Factor> factors, CostOrder order) {
    int[] assignment = new int[sizes.length];
    List<List<Factor>> byVariable = new ArrayList<>();
    for (int v = 0; v < sizes.length; v++) byVariable.add(new ArrayList<>());
    for (Factor f : factors) for (int v : f.scope()) byVariable.get(v).add(f);
    for (int sweep = 0; sweep < 4; sweep++) {
      boolean changed = false;
      for (int v = 0; v < sizes.length; v++) {
        int keep = assignment[v];
        Cost best = null;
        int bestValue = keep;
        for (int value = 0; value < sizes[v]; value++) {
          assignment[v] = value;
          Cost sum = Cost.ZERO;
          for (Factor f : byVariable.get(v)) sum = add(sum, f.at(assignment, sizes));
          if (better(sum, best, order)) {
            best = sum;
            bestValue = value;
          }
        }
        assignment[v] = bestValue;
        changed |= bestValue != keep;
      }
      if (!changed) break;
    }
    return new Result(assignment, total(assignment, sizes, factors), false);
  }

  /** The sum of every factor at a full assignment; null when one of them is impossible. */
  static Cost total(int[] assignment, int[] sizes, List<Factor> factors) {
    Cost sum = Cost.ZERO;
    for (Factor f : factors) sum = add(sum, f.at(assignment, sizes));
    return sum;
  }

  static Cost add(Cost a, Cost b) {
    return a == null || b == null ? null : a.plus(b);
  }

  static boolean better(Cost candidate, Cost incumbent, CostOrder order) {
    if (candidate == null) return false;
    return incumbent == null || order.compare(candidate, incumbent) < 0;
  }

  static String describe(int[] a) {
    return Arrays.toString(a);
  }
}
