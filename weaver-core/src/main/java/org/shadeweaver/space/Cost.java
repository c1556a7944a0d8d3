package org.shadeweaver.space;

import org.shadeweaver.program.Frequency;

/**
 * What a program costs per pixel, per vertex and per model (space-free paper, section 2.3), in the
 * units of the library's declared costs (about one instruction each).
 */
public record Cost(long pixel, long vertex, long model) {
  public static final Cost ZERO = new Cost(0, 0, 0);

  public Cost plus(Cost o) {
    return new Cost(pixel + o.pixel, vertex + o.vertex, model + o.model);
  }

  /** {@code amount} at one frequency. */
  public static Cost at(Frequency frequency, long amount) {
    return switch (frequency) {
      case PIXEL -> new Cost(amount, 0, 0);
      case VERTEX -> new Cost(0, amount, 0);
      case MODEL -> new Cost(0, 0, amount);
    };
  }

  @Override
  public String toString() {
    return "(pixel " + pixel + ", vertex " + vertex + ", model " + model + ")";
  }
}
