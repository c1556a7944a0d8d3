package org.shadeweaver.space;

import org.shadeweaver.program.Frequency;

/**
 * What a program costs per pixel, per vertex and per model (space-free paper, section 2.3), in the
 * units of the library's declared costs (about one instruction each).
 *
 * @param pixel the cost paid once per pixel
 * @param vertex the cost paid once per vertex
 * @param model the cost paid once per model, on the host
 */
public record Cost(long pixel, long vertex, long model) {
  /** Nothing at any frequency. */
  public static final Cost ZERO = new Cost(0, 0, 0);

  /**
   * {@return the sum of this cost and another, frequency by frequency}
   *
   * @param o the cost to add
   */
  public Cost plus(Cost o) {
    return new Cost(pixel + o.pixel, vertex + o.vertex, model + o.model);
  }

  /**
   * {@code amount} at one frequency.
   *
   * @param frequency where the amount is paid
   * @param amount what is paid there
   * @return the cost
   */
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
