package org.shadeweaver.space;

import org.shadeweaver.program.Frequency;
import org.shadeweaver.program.WovenGlobal;
import org.shadeweaver.program.WovenNode;
import org.shadeweaver.program.WovenProgram;

/**
 * The cost of woven stages: every coercion's declared cost at its node's frequency, and the derived
 * uniforms' at model frequency (once per model, on the host).
 */
public final class ProgramCost {
  private ProgramCost() {}

  /**
   * The cost of a fragment stage and (when not null) the vertex stage that feeds it.
   *
   * @param fragment the woven fragment stage
   * @param vertex the woven vertex stage, or null
   * @return the sum of their costs
   */
  public static Cost of(WovenProgram fragment, WovenProgram vertex) {
    Cost total = of(fragment);
    return vertex == null ? total : total.plus(of(vertex));
  }

  private static Cost of(WovenProgram program) {
    Cost total = Cost.ZERO;
    for (WovenGlobal g : program.reads()) {
      if (g.derivation() != null)
        total = total.plus(Cost.at(Frequency.MODEL, g.derivation().cost()));
    }
    for (WovenNode n : program.nodes()) {
      if (n.coercion() != null) total = total.plus(Cost.at(n.frequency(), n.coercion().cost()));
    }
    return total;
  }
}
