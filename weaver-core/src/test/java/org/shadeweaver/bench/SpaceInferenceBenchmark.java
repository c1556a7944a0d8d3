package org.shadeweaver.bench;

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
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.space.SpaceModel;

/**
 * Weave time in-process of synthetic space-free trees of 10 to 10,000 space-free nodes, space
 * inference (variable elimination over the whole tree) and both stages included, with a rigid
 * model and view declared. Run by {@code scripts/bench}.
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(value = 1, jvmArgsAppend = {"-Xms2g", "-Xmx2g", "-XX:+AlwaysPreTouch"})
@State(Scope.Benchmark)
public class SpaceInferenceBenchmark {
  @Param({"10", "100", "1000", "10000"})
  public int nodes;

  private Weaver weaver;
  private WeaveRequest request;

  @Setup
  public void setUp() {
    weaver = new Weaver(AtomLibrary.standard().library());
    request = WeaveRequest.of("space-free.tree", SpaceFreeTrees.generate(7, nodes))
        .withVertexStage(true).withSpaces(new SpaceModel(Set.of("O2W", "W2E")));
  }

  @Benchmark
  public String spaceFree() {
    return SyntheticTreeBenchmark.check(weaver.weave(request));
  }
}
