package org.shadeweaver.search;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.PriorityQueue;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.function.Predicate;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.types.Axis;
import org.shadeweaver.types.SemanticType;

/**
 * Finds the best sequence of coercions from a value's type to a type an input accepts (AST paper,
 * section 5.3). The paper explores its coercion tree breadth-first, cheapest child first; this runs
 * a best-first search over types ordered by ({@link SearchOrder}, then the coercions' library
 * order), which returns the same path without expanding a type twice. Results are memoized, so a
 * large tree pays for each distinct (from, to) pair once.
 */
public final class CoercionSearch {
  /** The AST paper's cut-off: enough for a tangent-space vector to a unit screen-space one. */
  public static final int MAX_DEPTH = 7;

  private final List<Atom> coercions;
  private final int[] costs;
  private final SearchOrder order;
  private final int maxDepth;
  private final Predicate<Atom> keepsLength;
  private final Map<List<SemanticType>, Optional<CoercionPath>> memo = new ConcurrentHashMap<>();

  /**
   * A search to the AST paper's depth in which no coercion keeps a unit vector unit.
   *
   * @param coercions the coercions to try, in library order (ties go to the earlier)
   * @param order how paths are ranked
   * @param model the cost of each coercion
   */
  public CoercionSearch(List<Atom> coercions, SearchOrder order, CostModel model) {
    this(coercions, order, model, MAX_DEPTH, c -> false);
  }

  /**
   * A search to {@code maxDepth} steps in which no coercion keeps a unit vector unit.
   *
   * @param coercions the coercions to try, in library order (ties go to the earlier)
   * @param order how paths are ranked
   * @param model the cost of each coercion
   * @param maxDepth the most coercions one path may hold
   */
  public CoercionSearch(List<Atom> coercions, SearchOrder order, CostModel model, int maxDepth) {
    this(coercions, order, model, maxDepth, c -> false);
  }

  /**
   * A search whose {@code keepsLength} coercions keep a unit vector unit despite their
   * {@code @resets length} (basis changes by a transform the application declared unitary).
   *
   * @param coercions the coercions to try, in library order (ties go to the earlier)
   * @param order how paths are ranked
   * @param model the cost of each coercion
   * @param maxDepth the most coercions one path may hold
   * @param keepsLength which coercions keep the length axis
   */
  public CoercionSearch(
      List<Atom> coercions,
      SearchOrder order,
      CostModel model,
      int maxDepth,
      Predicate<Atom> keepsLength) {
    this.coercions = List.copyOf(coercions);
    this.order = order;
    this.maxDepth = maxDepth;
    this.keepsLength = keepsLength;
    this.costs = new int[coercions.size()];
    for (int i = 0; i < costs.length; i++) costs[i] = model.cost(coercions.get(i));
  }

  /** {@return how this search ranks paths} */
  public SearchOrder order() {
    return order;
  }

  /**
   * The best path from {@code from} to a type covered by {@code target}, if one is short enough.
   *
   * @param from the type of the value at hand
   * @param target the type wanted, possibly with wildcards
   * @return the best path, or empty when none is within the depth; memoized
   */
  public Optional<CoercionPath> find(SemanticType from, SemanticType target) {
    return memo.computeIfAbsent(List.of(from, target), k -> search(from, target));
  }

  /**
   * Ranks two paths: this search's order, then the earlier coercions step by step.
   *
   * @param a a path
   * @param b another path
   * @return negative when {@code a} ranks first, positive when {@code b} does, 0 when they are the
   *     same
   */
  public int compare(CoercionPath a, CoercionPath b) {
    int byOrder = order.compare(a.length(), a.cost(), b.length(), b.cost());
    if (byOrder != 0) return byOrder;
    for (int i = 0; i < a.length(); i++) {
      int c = Integer.compare(rank(a.steps().get(i).coercion()), rank(b.steps().get(i).coercion()));
      if (c != 0) return c;
    }
    return 0;
  }

  private int rank(Atom coercion) {
    int i = coercions.indexOf(coercion);
    return i < 0 ? Integer.MAX_VALUE : i;
  }

  /**
   * A partial path in the search frontier: its last coercion (library index) and what precedes it.
   */
  private record Partial(SemanticType type, Partial previous, int coercion, int steps, int cost) {}

  private int comparePartials(Partial a, Partial b) {
    int byOrder = order.compare(a.steps, a.cost, b.steps, b.cost);
    if (byOrder != 0) return byOrder;
    return compareRanks(a, b);
  }

  /** Lexicographic comparison of two equally long paths' coercion indices. */
  private static int compareRanks(Partial a, Partial b) {
    if (a == b || a.previous == null || b.previous == null) return 0;
    int before = compareRanks(a.previous, b.previous);
    return before != 0 ? before : Integer.compare(a.coercion, b.coercion);
  }

  private Optional<CoercionPath> search(SemanticType from, SemanticType target) {
    SemanticType start = from.withoutVariables();
    PriorityQueue<Partial> frontier = new PriorityQueue<>(this::comparePartials);
    Set<SemanticType> done = new HashSet<>();
    frontier.add(new Partial(start, null, -1, 0, 0));
    while (!frontier.isEmpty()) {
      Partial p = frontier.poll();
      if (!done.add(p.type)) continue;
      if (p.type.isCoveredBy(target)) return Optional.of(toPath(from, p));
      if (p.steps >= maxDepth) continue;
      for (int i = 0; i < coercions.size(); i++) {
        Atom c = coercions.get(i);
        SemanticType next = apply(c, p.type, keepsLength.test(c));
        if (next != null && !done.contains(next)) {
          frontier.add(new Partial(next, p, i, p.steps + 1, p.cost + costs[i]));
        }
      }
    }
    return Optional.empty();
  }

  private CoercionPath toPath(SemanticType from, Partial end) {
    List<CoercionPath.Step> steps = new ArrayList<>();
    for (Partial p = end; p.previous != null; p = p.previous) {
      steps.add(0, new CoercionPath.Step(coercions.get(p.coercion), p.type, costs[p.coercion]));
    }
    return new CoercionPath(from, steps, end.cost);
  }

  /**
   * The type a coercion makes from a value of type {@code value}, or null when the value does not
   * fit its param. An axis that is a wildcard in both the param and the return is carried from the
   * value (as is the kind, when both are their family's wildcard kind); {@code @resets} axes become
   * wildcards.
   *
   * @param coercion a coercion atom
   * @param value the type of the value it is given
   * @return the type it makes, or null
   */
  public static SemanticType apply(Atom coercion, SemanticType value) {
    return apply(coercion, value, false);
  }

  /**
   * As {@link #apply(Atom, SemanticType)}; a unitary basis change keeps the length axis.
   *
   * @param coercion a coercion atom
   * @param value the type of the value it is given
   * @param keepsLength whether the coercion keeps a unit vector unit
   * @return the type it makes, or null
   */
  public static SemanticType apply(Atom coercion, SemanticType value, boolean keepsLength) {
    SemanticType param = coercion.params().get(0).type();
    if (!value.isCoveredBy(param)) return null;
    SemanticType result = coercion.returns().get(0).type();
    if (param.kind().isAny() && result.kind().isAny()) result = result.withKind(value.kind());
    if (param.axes().equals(result.axes())) {
      List<Axis> axes = result.axes();
      for (int i = 0; i < axes.size(); i++) {
        if (param.slots().get(i) == null && result.slots().get(i) == null) {
          result = result.with(axes.get(i).name(), value.slots().get(i));
        }
      }
    }
    for (String axis : coercion.resets()) {
      if (!(keepsLength && axis.equals("length"))) result = result.with(axis, null);
    }
    return result;
  }
}
