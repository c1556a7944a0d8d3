package org.shadeweaver;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.emit.GlslWriter;
import org.shadeweaver.emit.InterfaceLayout;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.emit.ShaderInterface;
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.search.CoercionSearch;
import org.shadeweaver.search.CostModel;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeChecker;
import org.shadeweaver.tree.TreeNode;
import org.shadeweaver.tree.TreeParser;
import org.shadeweaver.weave.FragmentStage;
import org.shadeweaver.weave.NameAllocator;
import org.shadeweaver.weave.StageSpec;
import org.shadeweaver.weave.StageWeaver;
import org.shadeweaver.weave.TopologicalSorter;
import org.shadeweaver.weave.VertexStage;
import org.shadeweaver.weave.WovenProgram;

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

  public Weaver(AtomLibrary library) {
    this.library = library;
    this.terminal = StageSpec.terminal("terminal", Stage.FRAGMENT, "fragColor",
        library.types().parse("VEC4_RGB"), "the pixel color");
    this.vertexTerminal = StageSpec.terminal("position", Stage.VERTEX, "position",
        library.types().parse("VEC4_C_PNT"), "the clip-space position");
  }

  public AtomLibrary library() {
    return library;
  }

  /**
   * The pipeline: parse the tree, check it, sort it, weave the fragment stage, lay out its
   * interface, write its GLSL; then, when asked, the same for the vertex stage that feeds it.
   * Each phase reports into one list of diagnostics, and weaving stops after a phase with errors.
   */
  public WeaveResult weave(WeaveRequest request) {
    Diagnostics diagnostics = new Diagnostics();
    ShadeTree tree = request.tree();
    if (tree == null) {
      SourceFile source = request.treeSource() != null ? request.treeSource()
          : SourceFile.read(request.treeFile(), diagnostics);
      if (source == null) return failed(diagnostics);
      tree = new TreeParser(diagnostics).parse(source);
    }
    String outputId = TreeChecker.checkStructure(tree, diagnostics);
    TreeChecker.checkAtoms(tree, library, diagnostics);
    if (diagnostics.hasErrors() || outputId == null) return failed(diagnostics);

    List<TreeNode> sorted = TopologicalSorter.sort(tree, outputId, diagnostics);
    if (diagnostics.hasErrors()) return failed(diagnostics);

    StageWeaver stages = new StageWeaver(library, search(request));
    StageSpec fragmentSpec = FragmentStage.spec(tree, sorted, library, terminal,
        request.variants(), request.renormalizeVaryings());
    WovenProgram fragment = stages.weave(fragmentSpec, names(request), diagnostics);
    if (fragment == null) return failed(diagnostics);
    WeaveResult.Stage fragmentStage = write(fragment, request.profile(), Map.of());
    if (!request.vertexStage()) return WeaveResult.of(fragmentStage, null, diagnostics.list());

    StageSpec vertexSpec = VertexStage.spec(fragment, library, vertexTerminal, request.variants(),
        diagnostics);
    if (vertexSpec == null) return failed(diagnostics);
    WovenProgram vertex = stages.weave(vertexSpec, names(request), diagnostics);
    if (vertex == null) return failed(diagnostics);
    VertexStage.checkAttributes(vertex, diagnostics);
    if (diagnostics.hasErrors()) return failed(diagnostics);
    WeaveResult.Stage vertexStage = write(vertex, request.profile(),
        varyingLocations(fragmentStage.shaderInterface()));
    return WeaveResult.of(fragmentStage, vertexStage, diagnostics.list());
  }

  /** Lays out a woven stage's interface, then writes its text as the layout says. */
  private WeaveResult.Stage write(WovenProgram program, Profile profile,
      Map<String, Integer> outputLocations) {
    ShaderInterface layout = InterfaceLayout.of(program, profile, outputLocations);
    String glsl = new GlslWriter(profile, library.types()).write(program, layout);
    return new WeaveResult.Stage(glsl, layout, program);
  }

  /** The locations the fragment stage reads its varyings at, for the vertex stage to write. */
  private static Map<String, Integer> varyingLocations(ShaderInterface fragment) {
    Map<String, Integer> locations = new HashMap<>();
    for (ShaderVariable v : fragment.withRole(ShaderVariable.Role.VARYING)) {
      locations.put(v.name(), v.location());
    }
    return locations;
  }

  private CoercionSearch search(WeaveRequest request) {
    return searches.computeIfAbsent(List.of(request.order(), request.variants()),
        k -> new CoercionSearch(library.coercions(request.variants()), request.order(),
            CostModel.declared()));
  }

  private static NameAllocator names(WeaveRequest request) {
    return new NameAllocator(request.profile().reservedWords());
  }

  private static WeaveResult failed(Diagnostics diagnostics) {
    return WeaveResult.of(null, null, diagnostics.list());
  }
}
