package org.shadeweaver.search;

import org.shadeweaver.atoms.Atom;

/**
 * The cost of running a coercion once. The default is the cost the atom declares (its instruction
 * count); space inference will substitute a model that weighs the stage a coercion runs in, so the
 * search takes costs from here and never from the atom directly.
 */
@FunctionalInterface
public interface CostModel {
  int cost(Atom coercion);

  static CostModel declared() {
    return Atom::cost;
  }
}
