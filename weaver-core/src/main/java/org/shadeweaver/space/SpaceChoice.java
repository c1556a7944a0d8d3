package org.shadeweaver.space;

import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * What space inference chose and why, as tools and the shader's header show it.
 *
 * @param spaces tree node id to the basis code chosen for it (T, O, W, E), space-free nodes only,
 *     in topological order
 * @param candidates each space-free node's allowed spaces (its operation class and the declared
 *     unitary transforms decide them), in the order ties prefer
 * @param perVertex the space-free nodes moved to the vertex stage (section 2.3)
 * @param cost the woven program's cost (both stages' coercions at their frequencies)
 * @param runnerUp the best other assignment of spaces, or null when there is none
 * @param runnerUpCost the cost of the program woven with {@code runnerUp}, or null
 * @param assumptions the unitary transforms the chosen spaces rely on
 * @param exact false when the minimization fell back to local search (a very entangled tree)
 */
public record SpaceChoice(
    Map<String, String> spaces,
    Map<String, List<String>> candidates,
    Set<String> perVertex,
    Cost cost,
    Map<String, String> runnerUp,
    Cost runnerUpCost,
    Set<String> assumptions,
    boolean exact) {
  /**
   * Copies the collections, so a choice cannot change.
   *
   * @param spaces tree node id to the basis code chosen
   * @param candidates each space-free node's allowed spaces
   * @param perVertex the space-free nodes moved to the vertex stage
   * @param cost the woven program's cost
   * @param runnerUp the best other assignment, or null
   * @param runnerUpCost the runner-up's cost, or null
   * @param assumptions the unitary transforms relied on
   * @param exact false when the minimization fell back to local search
   */
  public SpaceChoice {
    spaces = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(spaces));
    candidates = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(candidates));
    perVertex = Set.copyOf(perVertex);
    runnerUp = runnerUp == null ? null : Map.copyOf(runnerUp);
    assumptions = Set.copyOf(assumptions);
  }

  /**
   * The choice for a tree without space-free nodes: only the program's cost.
   *
   * @param cost the woven program's cost
   * @return a choice with no spaces
   */
  public static SpaceChoice fixed(Cost cost) {
    return new SpaceChoice(Map.of(), Map.of(), Set.of(), cost, null, null, Set.of(), true);
  }

  /**
   * The full name of a basis code, for comments.
   *
   * @param code a basis code: T, O, W, E or another
   * @return {@code tangent}, {@code object}, {@code world}, {@code eye}, or the code itself
   */
  public static String spaceName(String code) {
    return switch (code) {
      case "T" -> "tangent";
      case "O" -> "object";
      case "W" -> "world";
      case "E" -> "eye";
      case "C" -> "clip";
      case "S" -> "screen";
      default -> code;
    };
  }
}
