package org.shadeweaver;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.emit.GlslWriter;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.search.CoercionSearch;
import org.shadeweaver.search.CostModel;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.tree.Feature;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeChecker;
import org.shadeweaver.tree.TreeNode;
import org.shadeweaver.tree.TreeParser;
import org.shadeweaver.tree.Endpoint;
import org.shadeweaver.weave.InputMatcher;
import org.shadeweaver.weave.NameAllocator;
import org.shadeweaver.weave.ProgramAssembler;
import org.shadeweaver.weave.ProgramNode;
import org.shadeweaver.weave.Renamer;
import org.shadeweaver.weave.TopologicalSorter;
import org.shadeweaver.weave.Value;
import org.shadeweaver.weave.VertexStage;
import org.shadeweaver.emit.ShaderVariable;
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
  private final Map<List<Object>, CoercionSearch> searches = new java.util.concurrent.ConcurrentHashMap<>();

  public Weaver(AtomLibrary library) {
    this.library = library;
    this.terminal = new Atom("terminal", Stage.FRAGMENT,
        List.of(new Port("fragColor", library.types().parse("VEC4_RGB"), null, "the pixel color",
            Position.synthetic("terminal"))),
        List.of(), List.of(), List.of(), List.of(), -1, java.util.Set.of(), false, false, List.of(),
        "", Position.synthetic("terminal"), null);
    this.vertexTerminal = new Atom("position", Stage.VERTEX,
        List.of(new Port("position", library.types().parse("VEC4_C_PNT"), null,
            "the clip-space position", Position.synthetic("terminal"))),
        List.of(), List.of(), List.of(), List.of(), -1, java.util.Set.of(), false, false, List.of(),
        "", Position.synthetic("terminal"), null);
  }

  public AtomLibrary library() {
    return library;
  }

  /**
   * The pipeline: parse the tree, check it, sort it, rename, match inputs, assemble, write GLSL;
   * then, when asked, weave and write the vertex stage that feeds it. Each phase reports into one
   * list of diagnostics, and weaving stops after a phase with errors.
   */
  public WeaveResult weave(WeaveRequest request) {
    Diagnostics diagnostics = new Diagnostics();
    ShadeTree tree = request.tree();
    if (tree == null) {
      SourceFile source = request.treeSource() != null ? request.treeSource()
          : SourceFile.read(request.treeFile(), diagnostics);
      if (source == null) return failed(diagnostics);
      tree = new TreeParser(diagnostics, request.imports()).parse(source);
    }
    String outputId = TreeChecker.checkStructure(tree, diagnostics);
    TreeChecker.checkAtoms(tree, library, diagnostics);
    if (diagnostics.hasErrors() || outputId == null) return failed(diagnostics);

    List<TreeNode> sorted = TopologicalSorter.sort(tree, outputId, diagnostics);
    if (diagnostics.hasErrors()) return failed(diagnostics);

    List<ProgramNode> nodes = instantiate(tree, sorted, request.variants());
    NameAllocator names = new NameAllocator(request.profile().reservedWords());
    Renamer.rename(nodes.subList(0, nodes.size() - 1), library, names);

    CoercionSearch search = searches.computeIfAbsent(List.of(request.order(), request.variants()),
        k -> new CoercionSearch(library.coercions(request.variants()), request.order(), CostModel.declared()));
    var readType = Value.readType(Stage.FRAGMENT, library.types(), request.renormalizeVaryings(),
        g -> VertexStage.writtenType(library, g, request.variants()));
    InputMatcher matcher = new InputMatcher(library, search, names, readType, diagnostics);
    InputMatcher.Matched matched = matcher.match(tree, nodes, nodes.size() + 1);
    if (diagnostics.hasErrors()) return failed(diagnostics);

    WovenProgram program = ProgramAssembler.assemble(tree.name(), tree.path(), Stage.FRAGMENT, nodes,
        matched, library, readType);
    GlslWriter writer = new GlslWriter(request.profile(), library.types());
    GlslWriter.Emitted emitted = writer.write(program);
    if (!request.vertexStage()) {
      return new WeaveResult(emitted.glsl(), emitted.shaderInterface(), program, null,
          diagnostics.list());
    }

    WovenProgram vertex = VertexStage.weave(program, library, search,
        new NameAllocator(request.profile().reservedWords()), vertexTerminal, request.variants(),
        diagnostics);
    if (vertex == null) return failed(diagnostics);
    Map<String, Integer> locations = new HashMap<>();
    for (ShaderVariable v : emitted.shaderInterface().withRole(ShaderVariable.Role.VARYING)) {
      locations.put(v.name(), v.location());
    }
    GlslWriter.Emitted vertexEmitted = writer.write(vertex, locations);
    return new WeaveResult(emitted.glsl(), emitted.shaderInterface(), program,
        new WeaveResult.Stage(vertexEmitted.glsl(), vertexEmitted.shaderInterface(), vertex),
        diagnostics.list());
  }

  /** One program node per sorted tree node (ids by topological position, from 1), then the terminal. */
  private List<ProgramNode> instantiate(ShadeTree tree, List<TreeNode> sorted, List<String> variants) {
    Map<String, List<String>> features = new HashMap<>();
    for (Feature f : tree.features()) {
      for (Endpoint e : f.nodes()) {
        List<String> list = features.computeIfAbsent(e.node(), k -> new ArrayList<>());
        if (!list.contains(f.name())) list.add(f.name());
      }
    }
    List<ProgramNode> nodes = new ArrayList<>(sorted.size() + 1);
    for (int i = 0; i < sorted.size(); i++) {
      TreeNode t = sorted.get(i);
      nodes.add(ProgramNode.forAtom(i + 1, library.resolve(t.atom(), variants), t,
          features.getOrDefault(t.id(), List.of())));
    }
    nodes.add(ProgramNode.terminal(sorted.size() + 1, terminal));
    return nodes;
  }

  private static WeaveResult failed(Diagnostics diagnostics) {
    return new WeaveResult(null, null, null, null, diagnostics.list());
  }
}
