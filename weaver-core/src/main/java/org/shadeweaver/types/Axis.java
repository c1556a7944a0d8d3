package org.shadeweaver.types;

import java.util.List;

/**
 * One property axis of semantic types (length, basis, interpretation, ...) and its codes.
 *
 * @param name the axis's name, such as {@code basis}; a type variable ranges over the one named
 *     {@code basis}
 * @param codes the codes a type may hold on this axis, in registry order
 */
public record Axis(String name, List<String> codes) {
  /**
   * Copies the codes, so the axis cannot change after the registry reads it.
   *
   * @param name the axis's name, such as {@code basis}; a type variable ranges over the one named
   *     {@code basis}
   * @param codes the codes a type may hold on this axis, in registry order
   */
  public Axis {
    codes = List.copyOf(codes);
  }
}
