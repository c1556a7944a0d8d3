package org.shadeweaver;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.ConcurrentHashMap;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.emit.GlslWriter;
import org.shadeweaver.emit.InterfaceLayout;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.emit.ShaderInterface;
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.program.WovenProgram;
import org.shadeweaver.search.CoercionSearch;
import org.shadeweaver.search.CostModel;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.space.Cost;
import org.shadeweaver.space.ProgramCost;
import org.shadeweaver.space.SpaceChoice;
import org.shadeweaver.space.SpaceInference;
import org.shadeweaver.space.SpaceModel;
import org.shadeweaver.space.SpaceNode;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeChecker;
import org.shadeweaver.tree.TreeNode;
import org.shadeweaver.tree.TreeParser;
import org.shadeweaver.weave.FragmentStage;
import org.shadeweaver.weave.NameAllocator;
import org.shadeweaver.weave.PerVertexSplit;
import org.shadeweaver.weave.StageSpec;
import org.shadeweaver.weave.StageWeaver;
import org.shadeweaver.weave.TopologicalSorter;
import org.shadeweaver.weave.VertexStage;

/**
 * Weaves abstract shade trees into shaders (McGuire et al., "Abstract Shade Trees", I3D 2006).
 * Holds an atom library and weaves any number of trees against it; safe to share between threads.
 *
 * <pre>{@code
 * AtomLibrary.Loaded atoms = AtomLibrary.standard();
 * WeaveResult r = new Weaver(atoms.library()).weave(WeaveRequest.of(Path.of("glass.tree")));
 * if (r.succeeded()) System.out.print(r.glsl());
 * }</pre>
 */
public final class Weaver {
  private final AtomLibrary library;
  private final Atom terminal;
  private final Atom vertexTerminal;

  /** One memoizing search per (order, variants) asked for. */
  private final Map<List<Object>, CoercionSearch> searches = new ConcurrentHashMap<>();

  /**
   * A weaver of trees against {@code library}; it builds both stages' terminals from its types.
   *
   * @param library the atoms, already loaded without errors
   */
  public Weaver(AtomLibrary library) {
    this.library = library;
    this.terminal =
        StageSpec.terminal(
            "terminal",
            Stage.FRAGMENT,
            "fragColor",
            library.types().parse("VEC4_RGB"),
            "the pixel color");
    this.vertexTerminal =
        StageSpec.terminal(
            "position",
            Stage.VERTEX,
            "position",
            library.types().parse("VEC4_C_PNT"),
            "the clip-space position");
  }

  /** {@return the atoms this weaver weaves with} */
  public AtomLibrary library() {
    return library;
  }

  /**
   * The pipeline: parse the tree, check it, sort it, weave the fragment stage, lay out its
   * interface, write its GLSL; then, when asked, the same for the vertex stage that feeds it. Each
   * phase reports into one list of diagnostics, and weaving stops after a phase with errors.
   *
   * @param request what to weave and how
   * @return the shader and its interface, or the diagnostics that stopped it
   */
  public WeaveResult weave(WeaveRequest request) {
    return weave(request, null);
  }

  /**
   * Weaves with the spaces of space-free nodes given rather than chosen (null: chosen), so tests
   * can cost every alternative against the choice.
   */
  WeaveResult weave(WeaveRequest request, Map<String, String> forcedSpaces) {
    Diagnostics diagnostics = new Diagnostics();
    diagnostics.setStrict(request.strict());
    ShadeTree tree = request.tree();
    if (tree == null) {
      SourceFile source =
          request.treeSource() != null
              ? request.treeSource()
              : SourceFile.read(request.treeFile(), diagnostics);
      if (source == null) return failed(diagnostics);
      tree = new TreeParser(diagnostics, request.imports()).parse(source);
    }
    String outputId = TreeChecker.checkStructure(tree, diagnostics);
    TreeChecker.checkAtoms(tree, library, diagnostics);
    if (diagnostics.hasErrors() || outputId == null) return failed(diagnostics);
    if (request.output() != null) {
      outputId = previewed(tree, request.output(), diagnostics);
      if (outputId == null) return failed(diagnostics);
    }

    // A node preview leaves out what its node does not need: no warning for that.
    List<TreeNode> sorted =
        TopologicalSorter.sort(
            tree, outputId, request.output() == null ? diagnostics : new Diagnostics());
    if (diagnostics.hasErrors()) return failed(diagnostics);

    StageWeaver stages =
        new StageWeaver(
            library,
            search(request, Stage.FRAGMENT),
            search(request, Stage.VERTEX),
            new org.shadeweaver.space.LocalFrame(library, request.spaces(), request.variants()));
    StageSpec unplanned =
        FragmentStage.spec(
            tree,
            sorted,
            library,
            terminal,
            request.variants(),
            request.renormalizeVaryings(),
            Map.of());
    SpaceInference inference =
        new SpaceInference(
            library,
            search(request, Stage.FRAGMENT),
            search(request, Stage.VERTEX),
            request.spaces(),
            request.costOrder(),
            unplanned.readType(),
            request.variants());
    // One list for every call below: space inference indexes the stage once per list it is given.
    List<SpaceNode> spaceNodes = unplanned.spaceNodes();
    SpaceInference.Plan plan = inference.plan(spaceNodes, unplanned.arrows());
    if (forcedSpaces != null) plan = plan.withSpaces(forcedSpaces);
    Woven chosen =
        weaveStages(
            stages, inference, unplanned, spaceNodes, plan.spaces(), plan, request, diagnostics);
    if (chosen == null) return failed(diagnostics);
    SpaceChoice choice = choice(stages, unplanned, spaceNodes, plan, chosen, inference, request);

    WeaveResult.Stage fragmentStage = write(chosen.fragment, request.profile(), Map.of(), choice);
    if (!request.vertexStage())
      return WeaveResult.of(fragmentStage, null, choice, diagnostics.list());
    if (chosen.vertex == null) return failed(diagnostics);
    WeaveResult.Stage vertexStage =
        write(
            chosen.vertex,
            request.profile(),
            varyingLocations(fragmentStage.shaderInterface()),
            choice);
    return WeaveResult.of(fragmentStage, vertexStage, choice, diagnostics.list());
  }

  /** The node a request previews, when the tree has it; else an error and null. */
  private static String previewed(ShadeTree tree, String id, Diagnostics diagnostics) {
    for (TreeNode n : tree.nodes()) if (n.id().equals(id)) return id;
    List<String> ids = new java.util.ArrayList<>();
    for (TreeNode n : tree.nodes()) ids.add(n.id());
    diagnostics.error(
        org.shadeweaver.source.DiagnosticCode.USAGE_UNKNOWN_NODE,
        org.shadeweaver.source.Position.synthetic("command line"),
        "the tree has no node '" + id + "' to preview (it has " + String.join(", ", ids) + ")");
    return null;
  }

  /** Both stages woven with one assignment of spaces; the vertex stage null when it failed. */
  private record Woven(WovenProgram fragment, WovenProgram vertex) {}

  /**
   * Weaves the fragment stage with the given spaces, then the vertex stage that feeds it. The
   * vertex stage is woven even when only the fragment is asked for, when spaces were chosen, since
   * its cost is part of the choice; its errors count only when it was asked for.
   */
  private Woven weaveStages(
      StageWeaver stages,
      SpaceInference inference,
      StageSpec unplanned,
      List<SpaceNode> spaceNodes,
      Map<String, String> spaces,
      SpaceInference.Plan plan,
      WeaveRequest request,
      Diagnostics diagnostics) {
    StageSpec bound =
        unplanned
            .withBindings(plan.bindings(spaceNodes, spaces))
            .withHoistedUniforms(!spaces.isEmpty());
    PerVertexSplit split =
        PerVertexSplit.of(
            bound,
            plan.perVertex(),
            inference.conversions(spaceNodes, unplanned.arrows(), spaces, plan.perVertex()),
            library,
            request.variants());
    int size = unplanned.nodes().size();
    WovenProgram fragment = stages.weave(split.fragment(), names(request, size), diagnostics);
    if (fragment == null) return null;
    if (!request.vertexStage() && spaces.isEmpty()) return new Woven(fragment, null);
    Diagnostics vertexDiagnostics = request.vertexStage() ? diagnostics : new Diagnostics();
    StageSpec vertexSpec =
        VertexStage.spec(
            fragment, library, vertexTerminal, request.variants(), split, vertexDiagnostics);
    WovenProgram vertex =
        vertexSpec == null
            ? null
            : stages.weave(vertexSpec, names(request, size), vertexDiagnostics);
    if (vertex != null) VertexStage.checkAttributes(vertex, vertexDiagnostics);
    if (vertexDiagnostics.hasErrors()) vertex = null;
    return new Woven(fragment, vertex);
  }

  /** What was chosen, with the woven cost of the choice and of the runner-up. */
  private SpaceChoice choice(
      StageWeaver stages,
      StageSpec unplanned,
      List<SpaceNode> spaceNodes,
      SpaceInference.Plan plan,
      Woven chosen,
      SpaceInference inference,
      WeaveRequest request) {
    Cost cost = ProgramCost.of(chosen.fragment, chosen.vertex);
    if (plan.spaces().isEmpty()) return SpaceChoice.fixed(cost);
    Cost runnerUpCost = null;
    if (plan.runnerUp() != null) {
      Woven other =
          weaveStages(
              stages,
              inference,
              unplanned,
              spaceNodes,
              plan.runnerUp(),
              plan,
              request.withVertexStage(false),
              new Diagnostics());
      if (other != null) runnerUpCost = ProgramCost.of(other.fragment, other.vertex);
    }
    return new SpaceChoice(
        plan.spaces(),
        plan.domains(),
        plan.perVertex(),
        cost,
        plan.runnerUp(),
        runnerUpCost,
        assumptions(inference, plan, spaceNodes, chosen, request.spaces()),
        plan.exact());
  }

  /**
   * The unitary transforms the weave relies on: those joining the chosen metric spaces to eye
   * space, and those the woven coercions of either stage use as unitary.
   */
  private static Set<String> assumptions(
      SpaceInference inference,
      SpaceInference.Plan plan,
      List<SpaceNode> spaceNodes,
      Woven chosen,
      SpaceModel spaces) {
    Set<String> out = new TreeSet<>(inference.assumptions(plan, spaceNodes));
    out.addAll(spaces.assumptionsOf(chosen.fragment));
    out.addAll(spaces.assumptionsOf(chosen.vertex));
    return out;
  }

  /** Lays out a woven stage's interface, then writes its text as the layout says. */
  private WeaveResult.Stage write(
      WovenProgram program,
      Profile profile,
      Map<String, Integer> outputLocations,
      SpaceChoice choice) {
    ShaderInterface layout =
        InterfaceLayout.of(program, profile, outputLocations).withSpaceChoice(choice);
    GlslWriter.Text text = new GlslWriter(profile, library.types()).writeMapped(program, layout);
    return new WeaveResult.Stage(text.glsl(), layout, program, text.sourceMap());
  }

  /** The locations the fragment stage reads its varyings at, for the vertex stage to write. */
  private static Map<String, Integer> varyingLocations(ShaderInterface fragment) {
    Map<String, Integer> locations = new HashMap<>();
    for (ShaderVariable v : fragment.withRole(ShaderVariable.Role.VARYING)) {
      locations.put(v.name(), v.location());
    }
    return locations;
  }

  /**
   * The coercion search of one stage. A coercion reads only what its stage has: the fragment
   * stage's never read mesh attributes, the vertex stage's never read varyings, and the vertex
   * stage prefers a coercion's {@code @vertex-stage} variant (a tangent frame from the mesh
   * attributes instead of the interpolated varyings).
   */
  private CoercionSearch search(WeaveRequest request, Stage stage) {
    SpaceModel spaces = request.spaces();
    return searches.computeIfAbsent(
        List.of(request.order(), request.variants(), spaces, stage),
        k ->
            new CoercionSearch(
                VertexStage.coercions(library, request.variants(), stage, spaces),
                request.order(),
                CostModel.declared(),
                CoercionSearch.MAX_DEPTH,
                spaces::keepsLength));
  }

  /**
   * About the names a stage of {@code nodes} tree nodes takes: its ports, coercions and globals.
   */
  private static NameAllocator names(WeaveRequest request, int nodes) {
    return new NameAllocator(request.profile().reservedWords(), 4 * nodes + 256);
  }

  private static WeaveResult failed(Diagnostics diagnostics) {
    return WeaveResult.of(null, null, null, diagnostics.list());
  }
}
