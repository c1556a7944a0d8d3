package org.shadeweaver.tree;

import java.util.List;
import org.shadeweaver.source.Position;

/**
 * {@code feature "Name" { ids }}: a named, possibly overlapping, group of nodes.
 *
 * @param name the feature's name, written into the comment of each of its nodes
 * @param nodes its members, in the order written
 * @param position where the feature is declared
 */
public record Feature(String name, List<Endpoint> nodes, Position position) {
  /**
   * Copies the members.
   *
   * @param name the feature's name, written into the comment of each of its nodes
   * @param nodes its members, in the order written
   * @param position where the feature is declared
   */
  public Feature {
    nodes = List.copyOf(nodes);
  }
}
