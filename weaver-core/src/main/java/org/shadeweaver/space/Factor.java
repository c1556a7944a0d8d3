package org.shadeweaver.space;

import java.util.List;

/**
 * A cost over some of the space variables: one entry per combination of their values, the first
 * variable varying slowest. Variables are numbered; {@code sizes} holds each one's domain size.
 */
record Factor(List<Integer> scope, Cost[] table) {
  Factor {
    scope = List.copyOf(scope);
  }

  /** The entry for the given full assignment (indexed by variable number). */
  Cost at(int[] assignment, int[] sizes) {
    int index = 0;
    for (int v : scope) index = index * sizes[v] + assignment[v];
    return table[index];
  }

  /** Number of entries a factor over {@code scope} has. */
  static int entries(List<Integer> scope, int[] sizes) {
    int n = 1;
    for (int v : scope) n *= sizes[v];
    return n;
  }
}
