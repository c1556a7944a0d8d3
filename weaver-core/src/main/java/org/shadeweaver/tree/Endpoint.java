package org.shadeweaver.tree;

import org.shadeweaver.source.Position;

/**
 * One end of an arrow: a node, optionally pinned to one of its ports ({@code fresnel.ratio}).
 *
 * @param node the node's id
 * @param port the pinned port's name, or null for none
 * @param position where the end is written
 */
public record Endpoint(String node, String port, Position position) {
  /**
   * Checks that the end names a node and a position.
   *
   * @param node the node's id
   * @param port the pinned port's name, or null for none
   * @param position where the end is written
   */
  public Endpoint {
    if (node == null || position == null) throw new IllegalArgumentException();
  }

  @Override
  public String toString() {
    return port == null ? node : node + "." + port;
  }
}
