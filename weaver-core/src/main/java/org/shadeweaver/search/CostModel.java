package org.shadeweaver.search;

import org.shadeweaver.atoms.Atom;

/**
 * The cost of running a coercion once. The default is the cost the atom declares (its instruction
 * count); space inference will substitute a model that weighs the stage a coercion runs in, so the
 * search takes costs from here and never from the atom directly.
 */
@FunctionalInterface
public interface CostModel {
  /**
   * {@return what one run of the coercion costs; lower is preferred}
   *
   * @param coercion a coercion atom
   */
  int cost(Atom coercion);

  /** {@return the model that takes each atom's declared cost} */
  static CostModel declared() {
    return Atom::cost;
  }
}
