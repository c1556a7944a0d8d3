package org.shadeweaver.space;

import java.util.Comparator;

/**
 * How candidate programs are ranked (space-free paper, sections 2.3 and 3.2). The default is
 * lexicographic on (pixel, vertex, model): there are many more pixels than vertices, and more
 * vertices than models. A wire-frame renderer, with few pixels per vertex, ranks vertex cost first.
 * The weaver takes any comparator through {@code WeaveRequest.withCostOrder}.
 */
public interface CostOrder extends Comparator<Cost> {
  /** (pixel, vertex, model), lexicographically: the paper's default. */
  CostOrder LEXICOGRAPHIC =
      named(
          "lexicographic",
          Comparator.comparingLong(Cost::pixel)
              .thenComparingLong(Cost::vertex)
              .thenComparingLong(Cost::model));

  /** (vertex, pixel, model): the paper's example of another ordering, for wire-frame renderers. */
  CostOrder WIREFRAME =
      named(
          "wireframe",
          Comparator.comparingLong(Cost::vertex)
              .thenComparingLong(Cost::pixel)
              .thenComparingLong(Cost::model));

  /**
   * The label used on the command line.
   *
   * @return the name {@code --cost-order} takes
   */
  String label();

  /**
   * {@return an order of that label ranking costs by the comparator}
   *
   * @param label the name {@code --cost-order} takes
   * @param order how two costs compare
   */
  static CostOrder named(String label, Comparator<Cost> order) {
    return new CostOrder() {
      @Override
      public int compare(Cost a, Cost b) {
        return order.compare(a, b);
      }

      @Override
      public String label() {
        return label;
      }
    };
  }

  /**
   * The built-in order of that label, or null.
   *
   * @param label {@code lexicographic} or {@code wireframe}
   * @return the order, or null for any other label
   */
  static CostOrder named(String label) {
    for (CostOrder o : new CostOrder[] {LEXICOGRAPHIC, WIREFRAME}) {
      if (o.label().equals(label)) return o;
    }
    return null;
  }
}
