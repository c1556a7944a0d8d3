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
    List<Set<Factor>> byVariable = new ArrayList<>();
    List<Set<Integer>> neighbours = new ArrayList<>();
    for (int v = 0; v < n; v++) {
      byVariable.add(new LinkedHashSet<>());
      neighbours.add(new TreeSet<>());
    }
    List<Factor> constants = new ArrayList<>();
    for (Factor f : factors) {
      if (f.scope().isEmpty()) constants.add(f);
      for (int v : f.scope()) {
        byVariable.get(v).add(f);
        neighbours.get(v).addAll(f.scope());
      }
    }
    for (int v = 0; v < n; v++) neighbours.get(v).remove(v);
    // Min-degree order: a set ordered by (degree, variable), updated as edges fill in.
    TreeSet<long[]> ready =
        new TreeSet<>((a, b) -> a[0] != b[0] ? Long.compare(a[0], b[0]) : Long.compare(a[1], b[1]));
    long[][] keys = new long[n][];
    for (int v = 0; v < n; v++) {
      keys[v] = new long[] {neighbours.get(v).size(), v};
      ready.add(keys[v]);
    }
    List<Integer> orderOut = new ArrayList<>();
    List<Factor> argmins = new ArrayList<>();
    int[] scratch = new int[n];
    while (!ready.isEmpty()) {
      int x = (int) ready.pollFirst()[1];
      Set<Integer> scope = neighbours.get(x);
      if (scope.size() > MAX_SCOPE) return localSearch(sizes, factors, order);
      List<Factor> touching = new ArrayList<>(byVariable.get(x));
      List<Integer> rest = new ArrayList<>(scope);
      Factor[] made = eliminate(x, rest, touching, sizes, order, scratch);
      for (Factor f : touching) for (int v : f.scope()) if (v != x) byVariable.get(v).remove(f);
      for (int v : rest) {
        ready.remove(keys[v]);
        byVariable.get(v).add(made[0]);
        neighbours.get(v).remove(x);
        for (int w : rest) if (w != v) neighbours.get(v).add(w);
        keys[v] = new long[] {neighbours.get(v).size(), v};
        ready.add(keys[v]);
      }
      if (rest.isEmpty()) constants.add(made[0]);
      argmins.add(made[1]);
      orderOut.add(x);
    }
    Cost total = Cost.ZERO;
    for (Factor f : constants) total = add(total, f.table()[0]);
    int[] assignment = new int[n];
    for (int i = orderOut.size() - 1; i >= 0; i--) {
      Factor choice = argmins.get(i);
      assignment[orderOut.get(i)] = (int) choice.at(assignment, sizes).pixel();
    }
    return new Result(assignment, total, true);
  }

  /** The same sum with every variable's one-variable factors added into one. */
  static List<Factor> mergeUnary(int[] sizes, List<Factor> factors) {
    Cost[][] unary = new Cost[sizes.length][];
    List<Factor> out = new ArrayList<>();
    for (Factor f : factors) {
      if (f.scope().size() != 1) {
        out.add(f);
        continue;
      }
      int v = f.scope().get(0);
      if (unary[v] == null) {
        unary[v] = f.table().clone();
      } else {
        for (int i = 0; i < sizes[v]; i++) unary[v][i] = add(unary[v][i], f.table()[i]);
      }
    }
    for (int v = 0; v < sizes.length; v++) {
      if (unary[v] != null) out.add(new Factor(List.of(v), unary[v]));
    }
    return out;
  }

  /** The factor over {@code rest} left by minimizing out {@code x}, and the argmin as a factor. */
  private static Factor[] eliminate(
      int x,
      List<Integer> rest,
      List<Factor> touching,
      int[] sizes,
      CostOrder order,
      int[] assignment) {
    int entries = Factor.entries(rest, sizes);
    Cost[] best = new Cost[entries];
    Cost[] arg = new Cost[entries];
    for (int e = 0; e < entries; e++) {
      int rem = e;
      for (int i = rest.size() - 1; i >= 0; i--) {
        int v = rest.get(i);
        assignment[v] = rem % sizes[v];
        rem /= sizes[v];
      }
      for (int value = 0; value < sizes[x]; value++) {
        assignment[x] = value;
        Cost sum = Cost.ZERO;
        for (Factor f : touching) sum = add(sum, f.at(assignment, sizes));
        if (better(sum, best[e], order)) {
          best[e] = sum;
          arg[e] = new Cost(value, 0, 0);
        }
      }
      if (arg[e] == null) arg[e] = new Cost(0, 0, 0);
    }
    return new Factor[] {new Factor(rest, best), new Factor(rest, arg)};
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
