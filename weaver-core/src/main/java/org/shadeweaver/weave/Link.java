package org.shadeweaver.weave;

import org.shadeweaver.atoms.Port;

/**
 * How one input of a node is fed: the value it reads and why that one (a parent's output, the
 * param's default global, or a uniform introduced for it).
 */
public record Link(Port param, Value value, Source source) {
  public enum Source {
    PARENT,
    DEFAULT_GLOBAL,
    NEW_UNIFORM
  }
}
