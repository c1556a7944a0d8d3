package org.shadeweaver.tree;

import org.shadeweaver.source.Position;

/** One end of an arrow: a node, optionally pinned to one of its ports ({@code fresnel.ratio}). */
public record Endpoint(String node, String port, Position position) {
  public Endpoint {
    if (node == null || position == null) throw new IllegalArgumentException();
  }

  @Override
  public String toString() {
    return port == null ? node : node + "." + port;
  }
}
