package org.shadeweaver.program;

import java.util.List;
import org.shadeweaver.types.SemanticType;

/**
 * How one input of a woven node was linked and why (AST paper, section 5.3), for {@code weaver
 * explain}: the candidate linked, the best candidate from another parent output and why it lost,
 * and the parent outputs that cannot reach the param's type at all.
 *
 * @param node the id of the woven node whose input this is (an atom node or the terminal)
 * @param param the param linked
 * @param target the type the param wants
 * @param source where the value comes from: a parent, the default global or a new uniform
 * @param chosen the candidate linked (for a default global or new uniform, that global)
 * @param runnerUp the best candidate from another parent output, or null when there was none
 * @param reason why the runner-up lost, or why no parent output was linked
 * @param unreachable parent outputs no coercion path takes to {@code target} (empty paths)
 */
public record LinkDecision(
    int node,
    String param,
    SemanticType target,
    LinkSource source,
    Candidate chosen,
    Candidate runnerUp,
    String reason,
    List<Candidate> unreachable) {
  /**
   * Copies the list of unreachable outputs.
   *
   * @param node the id of the woven node whose input this is
   * @param param the param's name
   * @param target the param's type
   * @param source where the value comes from
   * @param chosen the value linked and its coercions
   * @param runnerUp the best candidate from another parent output, or null
   * @param reason why the runner-up lost, or why no parent output was linked
   * @param unreachable the parent outputs that cannot reach the param
   */
  public LinkDecision {
    unreachable = List.copyOf(unreachable);
  }

  /**
   * A value an input could read, with the coercions that take it to the param's type.
   *
   * @param treeId the tree node whose output this is; null for a global
   * @param port the output's name, or the global's
   * @param type the value's type before any coercion
   * @param steps the coercions in order (reused ones included); empty when it fits as it is
   * @param cost the steps' total cost
   */
  public record Candidate(
      String treeId, String port, SemanticType type, List<Step> steps, int cost) {
    /**
     * Copies the steps.
     *
     * @param treeId the tree node whose output this is; null for a global
     * @param port the output's name, or the global's
     * @param type the value's type before any coercion
     * @param steps the coercions in order
     * @param cost the steps' total cost
     */
    public Candidate {
      steps = List.copyOf(steps);
    }
  }

  /**
   * One coercion of a candidate's path.
   *
   * @param coercion the coercion atom's name
   * @param from the type it takes
   * @param to the type it gives
   * @param cost its cost
   */
  public record Step(String coercion, SemanticType from, SemanticType to, int cost) {}
}
