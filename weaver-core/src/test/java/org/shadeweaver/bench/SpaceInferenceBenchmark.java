package org.shadeweaver.bench;

import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.shadeweaver.SpaceFreeTrees;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.search.CoercionSearch;
import org.shadeweaver.search.CostModel;
import org.shadeweaver.search.SearchOrder;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.space.CostOrder;
import org.shadeweaver.space.SpaceInference;
import org.shadeweaver.space.SpaceModel;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeChecker;
import org.shadeweaver.tree.TreeNode;
import org.shadeweaver.tree.TreeParser;
import org.shadeweaver.weave.FragmentStage;
import org.shadeweaver.weave.StageSpec;
import org.shadeweaver.weave.TopologicalSorter;
import org.shadeweaver.weave.VertexStage;

/**
 * Synthetic space-free trees of 10 to 10,000 space-free nodes with a rigid model and view declared:
 * {@code search} times space inference alone (building the factors and variable elimination),
 * {@code spaceFree} the whole weave of both stages. Run by {@code scripts/bench}.
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
// Ten warm-up seconds: on two cores the JIT is still compiling (and recompiling) the weave after
// three, and later iterations run up to twice as fast as the first measured ones.
@Warmup(iterations = 10, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(
    value = 1,
    jvmArgsAppend = {"-Xms2g", "-Xmx2g", "-XX:+AlwaysPreTouch"})
@State(Scope.Benchmark)
public class SpaceInferenceBenchmark {
  @Param({"10", "100", "1000", "10000"})
  public int nodes;

  private Weaver weaver;
  private WeaveRequest request;
  private SpaceInference inference;
  private StageSpec spec;

  @Setup
  public void setUp() {
    AtomLibrary library = AtomLibrary.standard().library();
    weaver = new Weaver(library);
    String text = SpaceFreeTrees.generate(7, nodes);
    SpaceModel rigid = new SpaceModel(Set.of("O2W", "W2E"));
    request = WeaveRequest.of("space-free.tree", text).withVertexStage(true).withSpaces(rigid);
    Diagnostics diagnostics = new Diagnostics();
    ShadeTree tree = new TreeParser(diagnostics).parse(new SourceFile("space-free.tree", text));
    List<TreeNode> sorted =
        TopologicalSorter.sort(tree, TreeChecker.checkStructure(tree, diagnostics), diagnostics);
    Atom terminal =
        StageSpec.terminal(
            "terminal", Stage.FRAGMENT, "color", library.types().parse("VEC4_RGB"), "");
    spec = FragmentStage.spec(tree, sorted, library, terminal, List.of(), true, Map.of());
    inference =
        new SpaceInference(
            library,
            search(library, rigid, Stage.FRAGMENT),
            search(library, rigid, Stage.VERTEX),
            rigid,
            CostOrder.LEXICOGRAPHIC,
            spec.readType(),
            List.of());
  }

  private static CoercionSearch search(AtomLibrary library, SpaceModel spaces, Stage stage) {
    return new CoercionSearch(
        VertexStage.coercions(library, List.of(), stage, spaces),
        SearchOrder.PAPER,
        CostModel.declared(),
        CoercionSearch.MAX_DEPTH,
        spaces::keepsLength);
  }

  @Benchmark
  public SpaceInference.Plan search() {
    return inference.plan(spec.spaceNodes(), spec.arrows());
  }

  @Benchmark
  public String spaceFree() {
    return SyntheticTreeBenchmark.check(weaver.weave(request));
  }
}
