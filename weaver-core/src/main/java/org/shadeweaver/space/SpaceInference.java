package org.shadeweaver.space;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;
import java.util.function.Function;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.GlobalKind;
import org.shadeweaver.atoms.Operation;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.program.Frequency;
import org.shadeweaver.search.CoercionPath;
import org.shadeweaver.search.CoercionSearch;
import org.shadeweaver.tree.Arrow;
import org.shadeweaver.types.SemanticType;
import org.shadeweaver.weave.InputMatcher;
import org.shadeweaver.weave.StageSpec;
import org.shadeweaver.weave.VertexStage;

/**
 * Chooses the space of every space-free node (space-free paper, sections 2 and 3): a node whose
 * params share a basis variable ({@code VEC3_U_$s_NOR}) may run in any space its operation class
 * allows (metric work only where the viewer's metric holds, given the declared unitary transforms),
 * and the weaver picks the assignment of spaces whose coercions cost least in the cost order, per
 * pixel first. The cost is a sum of factors: per node, the coercions that bring its sources
 * (fixed-space parents, default uniforms and varyings) into its space and its results to
 * fixed-space consumers; per link between two space-free nodes, the coercion between their spaces.
 * Each coercion is costed at the frequency it runs at: a space-free varying is transformed in the
 * vertex stage and renormalized per pixel. {@link Elimination} minimizes the sum exactly. Sharing
 * of one coercion product by several consumers is not modelled (each consumer pays), which is what
 * makes the sum separable; the woven program's own cost is measured afterwards, and the gallery's
 * brute-force test checks the choice.
 */
public final class SpaceInference {
  /** The most readers one shared-varying factor spans. */
  private static final int SHARED_SCOPE = 4;

  /** Trees up to this many space-free nodes also get the runner-up (one elimination a value). */
  private static final int RUNNER_UP_LIMIT = 16;

  private final AtomLibrary library;
  private final CoercionSearch search;
  private final CoercionSearch vertexSearch;
  private final SpaceModel spaces;
  private final CostOrder order;
  private final Function<Global, SemanticType> readType;
  private final List<String> variants;
  private final LocalFrame frame;
  private final Map<Global, SemanticType> constantTypes = new HashMap<>();

  /**
   * Space inference over one library, with the searches and cost order of one weave.
   *
   * @param library the atoms, for their types and the vertex stage's providers
   * @param search the fragment stage's coercion search
   * @param vertexSearch the vertex stage's coercion search (its variant reads attributes)
   * @param spaces the declared unitary transforms, which decide where metric work may run
   * @param order how costs are ranked, per pixel first by default
   * @param readType the type the fragment stage reads a global at (a varying after interpolation)
   * @param variants the variant names the weave asks for
   */
  public SpaceInference(
      AtomLibrary library,
      CoercionSearch search,
      CoercionSearch vertexSearch,
      SpaceModel spaces,
      CostOrder order,
      Function<Global, SemanticType> readType,
      List<String> variants) {
    this.library = library;
    this.search = search;
    this.vertexSearch = vertexSearch;
    this.spaces = spaces;
    this.order = order;
    this.readType = readType;
    this.variants = variants;
    this.frame = new LocalFrame(library, spaces, variants);
  }

  /**
   * What was chosen: the space of each space-free node (tree id to basis code), the model's cost of
   * that choice and of the best other one (null when there is no other), and whether the
   * minimization was exact.
   *
   * @param spaces tree id to the basis code chosen, space-free nodes only
   * @param domains tree id to the spaces the node may take, in the order ties prefer
   * @param perVertex the space-free nodes moved to the vertex stage
   * @param cost the model's cost of the choice
   * @param runnerUp the best other assignment, or null when there is none
   * @param runnerUpCost the model's cost of the runner-up, or null
   * @param exact false when the minimization fell back to local search
   */
  public record Plan(
      Map<String, String> spaces,
      Map<String, List<String>> domains,
      Set<String> perVertex,
      Cost cost,
      Map<String, String> runnerUp,
      Cost runnerUpCost,
      boolean exact) {
    /**
     * Copies the collections, so a plan cannot change.
     *
     * @param spaces tree id to the basis code chosen, space-free nodes only
     * @param domains tree id to the spaces the node may take, in the order ties prefer
     * @param perVertex the space-free nodes moved to the vertex stage
     * @param cost the model's cost of the choice
     * @param runnerUp the best other assignment, or null when there is none
     * @param runnerUpCost the model's cost of the runner-up, or null
     * @param exact false when the minimization fell back to local search
     */
    public Plan {
      spaces = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(spaces));
      domains = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(domains));
      perVertex = Set.copyOf(perVertex);
      runnerUp = runnerUp == null ? null : Map.copyOf(runnerUp);
    }

    /** No space-free node: nothing to choose. */
    public static final Plan NONE =
        new Plan(Map.of(), Map.of(), Set.of(), Cost.ZERO, null, null, true);

    /**
     * This plan with other spaces (for comparing with every alternative in tests).
     *
     * @param other tree id to basis code, for the same nodes
     * @return the plan with those spaces, its costs as they were
     */
    public Plan withSpaces(Map<String, String> other) {
      return new Plan(other, domains, perVertex, cost, runnerUp, runnerUpCost, exact);
    }

    /**
     * Tree id to the bindings of its type variables, for the spaces given.
     *
     * @param nodes the stage's nodes
     * @param spaces tree id to basis code
     * @return tree id to (variable to code), space-free nodes only
     */
    public Map<String, Map<String, String>> bindings(
        List<SpaceNode> nodes, Map<String, String> spaces) {
      Map<String, Map<String, String>> out = new HashMap<>();
      for (SpaceNode n : nodes) {
        String space = spaces.get(n.treeNode().id());
        if (space == null) continue;
        Map<String, String> b = new HashMap<>();
        for (String v : variables(n.atom())) b.put(v, space);
        out.put(n.treeNode().id(), b);
      }
      return out;
    }
  }

  /**
   * The plan for the nodes of a fragment spec (its nodes in topological order, its arrows).
   *
   * @param spaceNodes the stage's nodes, in topological order (the terminal last)
   * @param allArrows the arrows between them
   * @return the spaces chosen, their cost and the runner-up's
   */
  public Plan plan(List<SpaceNode> spaceNodes, List<Arrow> allArrows) {
    Graph graph = graph(spaceNodes, allArrows);
    List<StageSpec.StageNode> nodes = graph.nodes();
    Arrows arrows = graph.arrows();
    Map<String, StageSpec.StageNode> byId = graph.byId();
    Map<String, Integer> variable = new LinkedHashMap<>();
    List<List<String>> domains = new ArrayList<>();
    for (StageSpec.StageNode n : nodes) {
      if (variablesOf(n.atom()).isEmpty()) continue;
      variable.put(n.treeNode().id(), domains.size());
      domains.add(domain(n.atom()));
    }
    if (variable.isEmpty()) return Plan.NONE;
    int[] sizes = domains.stream().mapToInt(List::size).toArray();
    Set<String> perVertex = perVertex(nodes, variable.keySet(), byId, arrows);
    List<Factor> factors = new ArrayList<>();
    Map<String, Map<Integer, Function<String, Cost>>> shared = new LinkedHashMap<>();
    for (StageSpec.StageNode n : nodes) {
      Integer x = variable.get(n.treeNode().id());
      if (x != null) {
        addNodeFactors(n, x, domains, variable, byId, arrows, perVertex, shared, factors);
      }
    }
    for (Map<Integer, Function<String, Cost>> users : shared.values()) {
      addSharedFactor(users, domains, factors);
    }
    factors = Elimination.mergeUnary(sizes, factors);
    Elimination.Result best = Elimination.minimize(sizes, factors, order);
    if (best.cost() == null) return Plan.NONE;
    Map<String, String> chosen = assignment(variable, domains, best.assignment());
    Elimination.Result second = runnerUp(sizes, factors, best);
    Map<String, List<String>> byNode = new LinkedHashMap<>();
    variable.forEach((id, x) -> byNode.put(id, domains.get(x)));
    return new Plan(
        chosen,
        byNode,
        perVertex,
        best.cost(),
        second == null ? null : assignment(variable, domains, second.assignment()),
        second == null ? null : second.cost(),
        best.exact());
  }

  /**
   * The best assignment that differs from {@code best} somewhere: the best with one variable held
   * at another value, over every variable and value (every other assignment differs from the best
   * at some variable, so this is exactly the second best). Only for small trees.
   */
  private Elimination.Result runnerUp(int[] sizes, List<Factor> factors, Elimination.Result best) {
    if (sizes.length > RUNNER_UP_LIMIT) return null;
    Elimination.Result out = null;
    for (int v = 0; v < sizes.length; v++) {
      for (int value = 0; value < sizes[v]; value++) {
        if (value == best.assignment()[v]) continue;
        List<Factor> pinned = new ArrayList<>(factors);
        Cost[] table = new Cost[sizes[v]];
        table[value] = Cost.ZERO;
        pinned.add(new Factor(new int[] {v}, table));
        Elimination.Result r = Elimination.minimize(sizes, pinned, order);
        if (r.cost() != null && (out == null || order.compare(r.cost(), out.cost()) < 0)) out = r;
      }
    }
    return out;
  }

  private static Map<String, String> assignment(
      Map<String, Integer> variable, List<List<String>> domains, int[] values) {
    Map<String, String> out = new LinkedHashMap<>();
    variable.forEach((id, x) -> out.put(id, domains.get(x).get(values[x])));
    return out;
  }

  /** Each atom's type variables, as {@link #variables} finds them. */
  private final Map<Atom, Set<String>> variablesOf = new java.util.IdentityHashMap<>();

  private Set<String> variablesOf(Atom atom) {
    return variablesOf.computeIfAbsent(atom, SpaceInference::variables);
  }

  /**
   * The stage's nodes and arrows indexed, for the lists given: plan and conversions get the same
   * lists from one weave, and a large tree's index is worth building once.
   */
  private record Graph(
      List<SpaceNode> spaceNodes,
      List<Arrow> allArrows,
      List<StageSpec.StageNode> nodes,
      Map<String, StageSpec.StageNode> byId,
      Arrows arrows) {}

  private Graph graph;

  private Graph graph(List<SpaceNode> spaceNodes, List<Arrow> allArrows) {
    if (graph != null && graph.spaceNodes() == spaceNodes && graph.allArrows() == allArrows) {
      return graph;
    }
    List<StageSpec.StageNode> nodes = stageNodes(spaceNodes);
    Map<String, StageSpec.StageNode> byId = new HashMap<>(2 * nodes.size()); // presized: no rehash
    for (StageSpec.StageNode n : nodes) byId.put(n.treeNode().id(), n);
    graph = new Graph(spaceNodes, allArrows, nodes, byId, new Arrows(allArrows));
    return graph;
  }

  /** The type variables of an atom's ports, in declaration order. */
  static Set<String> variables(Atom atom) {
    Set<String> out = new java.util.LinkedHashSet<>();
    for (List<Port> ports : List.of(atom.params(), atom.returns())) {
      for (Port p : ports) {
        for (String slot : p.type().slots())
          if (slot != null && slot.startsWith("$")) out.add(slot);
      }
    }
    return out;
  }

  /** The spaces where the viewer's metric holds, found on first use. */
  private Set<String> metric;

  /** The spaces the operation class allows. */
  private List<String> domain(Atom atom) {
    if (metric == null) metric = spaces.metricSpaces();
    List<String> out = new ArrayList<>();
    for (String s : SpaceModel.SPACES) {
      if (atom.operation() != Operation.METRIC || metric.contains(s)) out.add(s);
    }
    return out;
  }

  private static Map<String, String> bind(Atom atom, String space) {
    Map<String, String> b = new HashMap<>();
    for (String v : variables(atom)) b.put(v, space);
    return b;
  }

  /**
   * The space-free nodes that run per vertex (space-free paper, section 2.3): a space-dependent
   * node (affine, so interpolating its result is exact) whose every input comes from uniforms,
   * varyings or other per-vertex nodes. Decided before the spaces, since it does not depend on
   * them; topological order lets a node follow its parents.
   */
  private Set<String> perVertex(
      List<StageSpec.StageNode> nodes,
      Set<String> free,
      Map<String, StageSpec.StageNode> byId,
      Arrows arrows) {
    Set<String> out = new java.util.LinkedHashSet<>();
    for (StageSpec.StageNode n : nodes) {
      String id = n.treeNode().id();
      if (!free.contains(id) || n.atom().operation() != Operation.DEPENDENT) continue;
      boolean movable = true;
      for (Arrow a : arrows.into(id)) if (!out.contains(a.from().node())) movable = false;
      for (Port p : n.atom().params()) {
        Source s = source(n, p, byId, arrows);
        if (s == null || s.parent == null && s.global.kind() == GlobalKind.ATTRIBUTE)
          movable = false;
      }
      for (Port r : n.atom().returns())
        if (r.type().withoutVariables().storage() == null) movable = false;
      if (movable) out.add(id);
    }
    return out;
  }

  /** The factors of one space-free node: its inputs, and its results for fixed-space children. */
  private void addNodeFactors(
      StageSpec.StageNode n,
      int x,
      List<List<String>> domains,
      Map<String, Integer> variable,
      Map<String, StageSpec.StageNode> byId,
      Arrows arrows,
      Set<String> perVertex,
      Map<String, Map<Integer, Function<String, Cost>>> shared,
      List<Factor> factors) {
    List<String> mine = domains.get(x);
    boolean vertex = perVertex.contains(n.treeNode().id());
    for (Port p : n.atom().params()) {
      if (!p.type().hasVariables()) continue;
      Source source = source(n, p, byId, arrows);
      if (source == null) continue;
      Integer q = source.parent == null ? null : variable.get(source.parent.treeNode().id());
      if (q != null && q != x) {
        // A per-vertex parent reaches a per-pixel node as an interpolated varying.
        boolean interpolated = !vertex && perVertex.contains(source.parent.treeNode().id());
        Frequency at = vertex ? Frequency.VERTEX : Frequency.PIXEL;
        List<String> theirs = domains.get(q);
        Cost[] table = new Cost[theirs.size() * mine.size()];
        for (int a = 0; a < theirs.size(); a++) {
          SemanticType from = inSpace(source.type, theirs.get(a));
          for (int b = 0; b < mine.size(); b++) {
            SemanticType target = inSpace(p.type(), mine.get(b));
            table[a * mine.size() + b] =
                interpolated
                    ? interpolatedCost(from, target, mine.get(b)).cost()
                    : pathCost(from, target, at);
          }
        }
        factors.add(new Factor(new int[] {q, x}, table));
      } else {
        Cost[] table = new Cost[mine.size()];
        for (int b = 0; b < mine.size(); b++) {
          table[b] = sourceCost(source, inSpace(p.type(), mine.get(b)), mine.get(b), vertex);
        }
        factors.add(new Factor(new int[] {x}, table));
        if (source.global != null
            && source.global.kind() == GlobalKind.VARYING
            && source.global.type().hasVariables()) {
          // The vertex stage computes the varying once per space, whoever reads it.
          Global g = source.global;
          shared
              .computeIfAbsent(g.name(), k -> new LinkedHashMap<>())
              .put(x, space -> providerCost(g, space));
        }
      }
    }
    Cost[] toChildren = childrenCost(n, mine, variable, byId, arrows, vertex);
    if (toChildren != null) factors.add(new Factor(new int[] {x}, toChildren));
  }

  /** The arrows into and out of each node, indexed once. */
  private static final class Arrows {
    private final Map<String, List<Arrow>> into;
    private final Map<String, List<Arrow>> outOf;

    Arrows(List<Arrow> arrows) {
      into = new HashMap<>(2 * arrows.size());
      outOf = new HashMap<>(2 * arrows.size());
      for (Arrow a : arrows) {
        into.computeIfAbsent(a.to().node(), k -> new ArrayList<>()).add(a);
        outOf.computeIfAbsent(a.from().node(), k -> new ArrayList<>()).add(a);
      }
    }

    List<Arrow> into(String id) {
      return into.getOrDefault(id, List.of());
    }

    List<Arrow> outOf(String id) {
      return outOf.getOrDefault(id, List.of());
    }
  }

  /**
   * Where an input's value comes from, as matching will find it: a parent's output or a default.
   */
  private record Source(StageSpec.StageNode parent, SemanticType type, Global global) {}

  private Source source(
      StageSpec.StageNode n, Port p, Map<String, StageSpec.StageNode> byId, Arrows arrows) {
    List<Arrow> into = arrows.into(n.treeNode().id());
    boolean pinned = into.stream().anyMatch(a -> p.name().equals(a.to().port()));
    Source best = null;
    CoercionPath bestPath = null;
    SemanticType want = p.type().withoutVariables();
    for (Arrow a : into) {
      if (pinned ? !p.name().equals(a.to().port()) : a.to().port() != null) continue;
      StageSpec.StageNode parent = byId.get(a.from().node());
      if (parent == null) continue;
      for (Port o : parent.atom().returns()) {
        if (a.from().port() != null && !a.from().port().equals(o.name())) continue;
        Optional<CoercionPath> path = find(o.type().withoutVariables(), want);
        if (path.isEmpty()) continue;
        if (bestPath == null || search.compare(path.get(), bestPath) < 0) {
          best = new Source(parent, o.type(), null);
          bestPath = path.get();
        }
      }
    }
    if (best != null || p.defaultGlobal() == null) return best;
    Global g = n.atom().global(p.defaultGlobal());
    if (g == null) g = library.global(p.defaultGlobal());
    return g == null ? null : new Source(null, g.type(), g);
  }

  /**
   * How a per-vertex result reaches a per-pixel input: either interpolated as it is and coerced per
   * pixel, or first taken to the input's space in the vertex stage (a linear map, so interpolation
   * keeps it exact) and only renormalized per pixel, whichever costs less.
   *
   * @param convert the space to convert to in the vertex stage, or null to coerce per pixel
   */
  public record Arrival(Cost cost, String convert) {}

  /** The cheaper {@link Arrival} of a per-vertex value of type {@code from} at {@code target}. */
  private Arrival interpolatedCost(SemanticType from, SemanticType target, String space) {
    Cost perPixel = pathCost(interpolated(from), target, Frequency.PIXEL);
    String fromSpace = from.code("basis");
    if (fromSpace == null || fromSpace.equals(space)) return new Arrival(perPixel, null);
    SemanticType there = rebased.get(from, space, (t, s) -> t.with("basis", s));
    Cost converted =
        Elimination.add(
            pathCost(from, there, Frequency.VERTEX),
            pathCost(interpolated(there), target, Frequency.PIXEL));
    return Elimination.better(converted, perPixel, order)
        ? new Arrival(converted, space)
        : new Arrival(perPixel, null);
  }

  /**
   * For the chosen spaces: each per-vertex node's results to take to another space in the vertex
   * stage before interpolation (tree id to spaces), where that is what the cost chose.
   *
   * @param spaceNodes the stage's nodes
   * @param allArrows the arrows between them
   * @param chosen tree id to the basis code chosen
   * @param perVertex the space-free nodes moved to the vertex stage
   * @return tree id to the spaces its results are taken to before interpolation
   */
  public Map<String, Set<String>> conversions(
      List<SpaceNode> spaceNodes,
      List<Arrow> allArrows,
      Map<String, String> chosen,
      Set<String> perVertex) {
    Graph graph = graph(spaceNodes, allArrows);
    List<StageSpec.StageNode> nodes = graph.nodes();
    Arrows arrows = graph.arrows();
    Map<String, StageSpec.StageNode> byId = graph.byId();
    Map<String, Set<String>> out = new LinkedHashMap<>();
    for (StageSpec.StageNode n : nodes) {
      String space = chosen.get(n.treeNode().id());
      if (space == null || perVertex.contains(n.treeNode().id())) continue;
      for (Port p : n.atom().params()) {
        if (!p.type().hasVariables()) continue;
        Source source = source(n, p, byId, arrows);
        if (source == null || source.parent == null) continue;
        String parent = source.parent.treeNode().id();
        if (!perVertex.contains(parent) || !chosen.containsKey(parent)) continue;
        SemanticType from = inSpace(source.type, chosen.get(parent));
        Arrival a = interpolatedCost(from, inSpace(p.type(), space), space);
        if (a.convert() != null) out.computeIfAbsent(parent, k -> new TreeSet<>()).add(a.convert());
      }
    }
    return out;
  }

  /**
   * The cost of bringing a fixed source (parent output or default global) to {@code target}, for a
   * node that runs per vertex ({@code vertex}) or per pixel.
   */
  private Cost sourceCost(Source source, SemanticType target, String space, boolean vertex) {
    if (source.global == null) return pathCost(source.type, target, Frequency.PIXEL);
    Global g = source.global;
    if (g.kind() == GlobalKind.VARYING && g.type().hasVariables()) {
      return freeVaryingCost(g, target, space, vertex);
    }
    // Work on a uniform alone is hoisted to the host, once per model.
    if (g.kind() == GlobalKind.UNIFORM) return uniformCost(g, target, vertex);
    if (vertex) return pathCost(g.type(), target, Frequency.VERTEX);
    return pathCost(readType.apply(g), target, Frequency.PIXEL);
  }

  /**
   * A space-free varying in {@code space}: its vertex atom transforms its mesh attribute there per
   * vertex; the fragment stage reads it after interpolation and coerces (renormalizes) per pixel.
   */
  private Cost freeVaryingCost(Global g, SemanticType target, String space, boolean vertexNode) {
    if (frame.isConstant(g, space)) {
      // A basis vector of the frame: a constant, never interpolated or renormalized (2.4).
      Frequency at = vertexNode ? Frequency.VERTEX : Frequency.PIXEL;
      return pathCost(constantTypes.computeIfAbsent(g, LocalFrame::constantType), target, at);
    }
    SemanticType written = writtenTypes.get(g, space, this::written);
    if (written == null || providerCost(g, space) == null) return null;
    if (vertexNode) return pathCost(written, target, Frequency.VERTEX);
    return pathCost(interpolated(written), target, Frequency.PIXEL);
  }

  /**
   * What the vertex stage pays to compute a space-free varying in {@code space}: its vertex atom's
   * inputs coerced from their mesh attributes, less the coercions the clip-space position already
   * makes from the same attribute (coercion products are shared).
   */
  private Cost providerCost(Global g, String space) {
    if (frame.isConstant(g, space)) return Cost.ZERO;
    return providerCosts.get(g, space, this::vertexCost);
  }

  /** The type the vertex atom of a space-free varying writes it with in {@code space}. */
  private SemanticType written(Global g, String space) {
    Atom provider = VertexStage.provider(library, g.name(), variants);
    if (provider == null) return null;
    Port ret = provider.output(g.name());
    return (ret != null ? ret.type() : g.type()).bind(bind(provider, space));
  }

  /** {@link #providerCost}, computed. */
  private Cost vertexCost(Global g, String space) {
    Atom provider = VertexStage.provider(library, g.name(), variants);
    if (provider == null) return null;
    Cost vertex = Cost.ZERO;
    for (Port p : provider.params()) {
      if (!p.type().hasVariables() || p.defaultGlobal() == null) continue;
      Global attribute = provider.global(p.defaultGlobal());
      if (attribute == null) attribute = library.global(p.defaultGlobal());
      if (attribute == null) return null;
      Optional<CoercionPath> path = vertexSearch.find(attribute.type(), inSpace(p.type(), space));
      if (path.isEmpty()) return null;
      vertex = vertex.plus(Cost.at(Frequency.VERTEX, beyondPosition(attribute, path.get())));
    }
    return vertex;
  }

  /** The cost of the steps of {@code path} that the clip-space position does not make too. */
  private int beyondPosition(Global attribute, CoercionPath path) {
    Atom position = library.atom(VertexStage.POSITION_ATOM);
    int shared = 0;
    if (position != null
        && !position.params().isEmpty()
        && attribute.name().equals(position.params().get(0).defaultGlobal())) {
      Optional<CoercionPath> clip =
          vertexSearch.find(attribute.type(), position.params().get(0).type());
      if (clip.isPresent()) {
        List<CoercionPath.Step> a = path.steps();
        List<CoercionPath.Step> b = clip.get().steps();
        for (int i = 0;
            i < Math.min(a.size(), b.size()) && a.get(i).coercion() == b.get(i).coercion();
            i++) {
          shared += a.get(i).cost();
        }
      }
    }
    return path.cost() - shared;
  }

  /**
   * One factor over every node that reads a space-free varying: the vertex stage pays for each
   * distinct space they pick once. Past {@link #SHARED_SCOPE} readers, each pays alone (an
   * over-estimate that keeps the factors small).
   */
  private static void addSharedFactor(
      Map<Integer, Function<String, Cost>> users,
      List<List<String>> domains,
      List<Factor> factors) {
    List<Integer> scope = new ArrayList<>(new TreeSet<>(users.keySet()));
    Function<String, Cost> provider = users.values().iterator().next();
    Map<String, Cost> bySpace = new HashMap<>();
    for (String s : SpaceModel.SPACES) bySpace.put(s, provider.apply(s));
    Function<String, Cost> cost = bySpace::get;
    if (scope.size() > SHARED_SCOPE) {
      for (int x : scope) {
        Cost[] table = new Cost[domains.get(x).size()];
        for (int b = 0; b < table.length; b++) table[b] = cost.apply(domains.get(x).get(b));
        factors.add(new Factor(new int[] {x}, table));
      }
      return;
    }
    int[] sizes = scope.stream().mapToInt(x -> domains.get(x).size()).toArray();
    int entries = 1;
    for (int s : sizes) entries *= s;
    Cost[] table = new Cost[entries];
    for (int e = 0; e < entries; e++) {
      Set<String> spaces = new TreeSet<>();
      int rem = e;
      for (int i = scope.size() - 1; i >= 0; i--) {
        spaces.add(domains.get(scope.get(i)).get(rem % sizes[i]));
        rem /= sizes[i];
      }
      Cost sum = Cost.ZERO;
      for (String s : spaces) sum = Elimination.add(sum, cost.apply(s));
      table[e] = sum;
    }
    factors.add(new Factor(scope.stream().mapToInt(Integer::intValue).toArray(), table));
  }

  /** What the node's variable-typed results cost to bring to its fixed-space children. */
  private Cost[] childrenCost(
      StageSpec.StageNode n,
      List<String> mine,
      Map<String, Integer> variable,
      Map<String, StageSpec.StageNode> byId,
      Arrows arrows,
      boolean vertex) {
    Cost[] table = null;
    for (Arrow a : arrows.outOf(n.treeNode().id())) {
      StageSpec.StageNode child = byId.get(a.to().node());
      if (child == null || variable.containsKey(child.treeNode().id())) continue;
      Port bestIn = null;
      Port bestOut = null;
      CoercionPath bestPath = null;
      for (Port o : n.atom().returns()) {
        if (!o.type().hasVariables()) continue;
        for (Port in : child.atom().params()) {
          if (a.to().port() != null && !a.to().port().equals(in.name())) continue;
          // The result bound to each candidate space: with its basis a wildcard, a result would
          // never reach a child that names a space (CubeMap's world-space direction).
          for (String space : mine) {
            Optional<CoercionPath> path = find(inSpace(o.type(), space), in.type());
            if (path.isPresent()
                && (bestPath == null || search.compare(path.get(), bestPath) < 0)) {
              bestPath = path.get();
              bestIn = in;
              bestOut = o;
            }
          }
        }
      }
      if (bestIn == null) continue;
      if (table == null) {
        table = new Cost[mine.size()];
        java.util.Arrays.fill(table, Cost.ZERO);
      }
      for (int b = 0; b < mine.size(); b++) {
        SemanticType from = inSpace(bestOut.type(), mine.get(b));
        if (vertex) from = interpolated(from);
        table[b] = Elimination.add(table[b], pathCost(from, bestIn.type(), Frequency.PIXEL));
      }
    }
    return table;
  }

  /**
   * The cost of the best coercion path at one frequency, found by that stage's search (the vertex
   * stage's coercions read attributes, the fragment stage's varyings); null when there is none.
   */
  private Cost pathCost(SemanticType from, SemanticType to, Frequency frequency) {
    // The search memoizes too, but by value; most types here are this inference's own (cached
    // below), so an identity lookup answers nearly every call without hashing a type.
    Map<SemanticType, Optional<Cost>> costs =
        pathCosts.get(frequency).computeIfAbsent(from, k -> new java.util.IdentityHashMap<>());
    Optional<Cost> cost = costs.get(to);
    if (cost == null) {
      CoercionSearch s = frequency == Frequency.VERTEX ? vertexSearch : search;
      cost = s.find(from, to).map(p -> Cost.at(frequency, p.cost()));
      costs.put(to, cost);
    }
    return cost.orElse(null);
  }

  /** The fragment search's path, memoized here by identity as {@link #pathCost} is. */
  private Optional<CoercionPath> find(SemanticType from, SemanticType to) {
    Map<SemanticType, Optional<CoercionPath>> found =
        paths.computeIfAbsent(from, k -> new java.util.IdentityHashMap<>());
    Optional<CoercionPath> path = found.get(to);
    if (path == null) {
      path = search.find(from, to);
      found.put(to, path);
    }
    return path;
  }

  private final Map<SemanticType, Map<SemanticType, Optional<CoercionPath>>> paths =
      new java.util.IdentityHashMap<>();

  /** {@link #pathCost} by frequency, then source and target type (by identity). */
  private final Map<Frequency, Map<SemanticType, Map<SemanticType, Optional<Cost>>>> pathCosts =
      new java.util.EnumMap<>(Frequency.class);

  {
    for (Frequency f : Frequency.values()) pathCosts.put(f, new java.util.IdentityHashMap<>());
  }

  /**
   * A uniform's coercions run once per model on the host when they read no other global that varies
   * (a tangent frame does); otherwise where the node runs.
   */
  private Cost uniformCost(Global g, SemanticType target, boolean vertex) {
    Frequency at = vertex ? Frequency.VERTEX : Frequency.PIXEL;
    Optional<CoercionPath> path = (vertex ? vertexSearch : search).find(g.type(), target);
    if (path.isEmpty()) return null;
    return Cost.at(
        InputMatcher.isHostComputable(path.get()) ? Frequency.MODEL : at, path.get().cost());
  }

  /*
   * Types in a space, and after interpolation, and the vertex stage's costs: each made once (a type
   * is costly to build, and the same few are asked for at every node). Keyed by identity: the nodes
   * of one atom share its port types, so a lookup is one probe.
   */
  private final PerSpace<SemanticType, SemanticType> bySpace = new PerSpace<>();
  private final PerSpace<SemanticType, SemanticType> rebased = new PerSpace<>();
  private final PerSpace<Global, SemanticType> writtenTypes = new PerSpace<>();
  private final PerSpace<Global, Cost> providerCosts = new PerSpace<>();
  private final Map<SemanticType, SemanticType> interpolatedTypes =
      new java.util.IdentityHashMap<>();

  /** {@code type} with its basis variables bound to {@code space}. */
  private SemanticType inSpace(SemanticType type, String space) {
    if (!type.hasVariables()) return type;
    return bySpace.get(type, space, SpaceInference::bound);
  }

  private static SemanticType bound(SemanticType type, String space) {
    Map<String, String> b = new HashMap<>();
    for (String slot : type.slots()) if (slot != null && slot.startsWith("$")) b.put(slot, space);
    return type.bind(b);
  }

  private SemanticType interpolated(SemanticType type) {
    return interpolatedTypes.computeIfAbsent(type, k -> library.types().afterInterpolation(type));
  }

  /**
   * A value for each key (by identity) and space of {@link SpaceModel#SPACES}, made on first use;
   * null values are kept too. Another space code is made every time (none is asked for today).
   */
  private static final class PerSpace<K, V> {
    private static final Object NONE = new Object();
    private final Map<K, Object[]> values = new java.util.IdentityHashMap<>();

    @SuppressWarnings("unchecked")
    V get(K key, String space, java.util.function.BiFunction<K, String, V> make) {
      int index = SpaceModel.SPACES.indexOf(space);
      if (index < 0) return make.apply(key, space);
      Object[] row = values.computeIfAbsent(key, k -> new Object[SpaceModel.SPACES.size()]);
      if (row[index] == null) {
        V made = make.apply(key, space);
        row[index] = made == null ? NONE : made;
      }
      return row[index] == NONE ? null : (V) row[index];
    }
  }

  /**
   * The unitary transforms the chosen spaces rely on, for the shader's header.
   *
   * @param plan the plan chosen
   * @param nodes the stage's nodes
   * @return transform codes such as {@code O2W}, sorted
   */
  public Set<String> assumptions(Plan plan, List<SpaceNode> nodes) {
    Set<String> out = new TreeSet<>();
    for (SpaceNode n : nodes) {
      String s = plan.spaces().get(n.treeNode().id());
      if (s != null && n.atom().operation() == Operation.METRIC)
        out.addAll(spaces.assumptionsFor(s));
    }
    return out;
  }

  /**
   * The nodes as the inference's own methods read them: only the tree node and the atom matter
   * here, so features, bindings and writes are left empty.
   */
  private static List<StageSpec.StageNode> stageNodes(List<SpaceNode> nodes) {
    List<StageSpec.StageNode> out = new ArrayList<>(nodes.size());
    for (SpaceNode n : nodes)
      out.add(StageSpec.StageNode.of(n.treeNode(), n.atom(), List.of(), Map.of()));
    return out;
  }
}
