package org.shadeweaver.tree;

/**
 * A plain dependency arrow {@code from -> to}: {@code to} reads something {@code from} makes.
 *
 * @param from the node that makes a value
 * @param to the node that reads it
 */
public record Arrow(Endpoint from, Endpoint to) {
  /**
   * Checks that both ends are given.
   *
   * @param from the node that makes a value
   * @param to the node that reads it
   */
  public Arrow {
    if (from == null || to == null) throw new IllegalArgumentException();
  }
}
