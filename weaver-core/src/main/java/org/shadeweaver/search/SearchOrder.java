package org.shadeweaver.search;

/**
 * How coercion paths are ranked. {@link #PAPER} is the AST paper's (fewest steps, then lowest cost:
 * "a short coercion path is likely semantically closer"); {@link #CHEAPEST} ranks by lowest total
 * cost, then fewest steps. Remaining ties go to the earlier coercions in library order.
 */
public enum SearchOrder {
  PAPER("paper"),
  CHEAPEST("cheapest");

  private final String label;

  SearchOrder(String label) {
    this.label = label;
  }

  public String label() {
    return label;
  }

  public static SearchOrder named(String name) {
    for (SearchOrder o : values()) if (o.label.equals(name)) return o;
    return null;
  }

  /** Compares two (steps, cost) pairs in this order. */
  public int compare(int stepsA, int costA, int stepsB, int costB) {
    if (this == PAPER) {
      return stepsA != stepsB ? Integer.compare(stepsA, stepsB) : Integer.compare(costA, costB);
    }
    return costA != costB ? Integer.compare(costA, costB) : Integer.compare(stepsA, stepsB);
  }
}
