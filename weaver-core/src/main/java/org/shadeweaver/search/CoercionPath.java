package org.shadeweaver.search;

import java.util.List;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.types.SemanticType;

/**
 * A sequence of coercions taking a value of type {@code from} to {@code result()}; empty when the
 * value already fits.
 */
public record CoercionPath(SemanticType from, List<Step> steps, int cost) {
  public CoercionPath {
    steps = List.copyOf(steps);
  }

  /** One coercion and the type it produces. */
  public record Step(Atom coercion, SemanticType result, int cost) {}

  public int length() {
    return steps.size();
  }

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
