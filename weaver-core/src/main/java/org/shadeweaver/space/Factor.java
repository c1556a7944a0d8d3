package org.shadeweaver.space;

/**
 * A cost over some of the space variables: one entry per combination of their values, the first
 * variable varying slowest. Variables are numbered; {@code sizes} holds each one's domain size.
 * Identity is the factor itself (elimination keeps factors in sets), and the scope is a plain array
 * since looking entries up is the search's inner loop.
 */
final class Factor {
  private final int[] scope;
  private final Cost[] table;

  Factor(int[] scope, Cost[] table) {
    this.scope = scope.clone();
    this.table = table;
  }

  int[] scope() {
    return scope;
  }

  Cost[] table() {
    return table;
  }

  /** The entry for the given full assignment (indexed by variable number). */
  Cost at(int[] assignment, int[] sizes) {
    int index = 0;
    for (int v : scope) index = index * sizes[v] + assignment[v];
    return table[index];
  }

  /** Number of entries a factor over {@code scope} has. */
  static int entries(int[] scope, int[] sizes) {
    int n = 1;
    for (int v : scope) n *= sizes[v];
    return n;
  }
}
