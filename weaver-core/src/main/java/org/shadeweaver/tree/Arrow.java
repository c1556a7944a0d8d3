package org.shadeweaver.tree;

/** A plain dependency arrow {@code from -> to}: {@code to} reads something {@code from} makes. */
public record Arrow(Endpoint from, Endpoint to) {
  public Arrow {
    if (from == null || to == null) throw new IllegalArgumentException();
  }
}
