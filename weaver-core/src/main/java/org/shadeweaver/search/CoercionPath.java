package org.shadeweaver.search;

import java.util.List;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.types.SemanticType;

/**
 * A sequence of coercions taking a value of type {@code from} to {@code result()}; empty when the
 * value already fits.
 *
 * @param from the type of the value the path starts from
 * @param steps the coercions, in the order they run
 * @param cost the sum of the steps' costs
 */
public record CoercionPath(SemanticType from, List<Step> steps, int cost) {
  /**
   * Copies the steps.
   *
   * @param from the type of the value the path starts from
   * @param steps the coercions, in the order they run
   * @param cost the sum of the steps' costs
   */
  public CoercionPath {
    steps = List.copyOf(steps);
  }

  /**
   * One coercion and the type it produces.
   *
   * @param coercion the coercion atom
   * @param result the type it makes
   * @param cost what it costs under the search's cost model
   */
  public record Step(Atom coercion, SemanticType result, int cost) {}

  /** {@return the number of coercions} */
  public int length() {
    return steps.size();
  }

  /** {@return the type the path ends in: {@code from} when there are no steps} */
  public SemanticType result() {
    return steps.isEmpty() ? from : steps.get(steps.size() - 1).result();
  }

  @Override
  public String toString() {
    StringBuilder out = new StringBuilder(from.toString());
    for (Step s : steps)
      out.append(" -[").append(s.coercion().name()).append("]-> ").append(s.result());
    return out.toString();
  }
}
