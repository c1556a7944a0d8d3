package org.shadeweaver.types;

import java.util.List;

/** One property axis of semantic types (length, basis, interpretation, ...) and its codes. */
public record Axis(String name, List<String> codes) {
  public Axis {
    codes = List.copyOf(codes);
  }
}
