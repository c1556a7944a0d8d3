package org.shadeweaver.tree;

import java.util.List;
import org.shadeweaver.source.Position;

/** {@code feature "Name" { ids }}: a named, possibly overlapping, group of nodes. */
public record Feature(String name, List<Endpoint> nodes, Position position) {
  public Feature {
    nodes = List.copyOf(nodes);
  }
}
