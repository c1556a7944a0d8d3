package org.shadeweaver.bench;

import java.io.IOException;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;

/**
 * Weave time in-process of the bumpy glass example (its tree built from three effect files: reading
 * them is part of each weave), glsl110, fragment stage. Run by {@code scripts/bench}.
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
// Ten warm-up seconds: on two cores the JIT is still compiling (and recompiling) the weave after
// three, and later iterations run up to twice as fast as the first measured ones.
@Warmup(iterations = 10, time = 1)
@Measurement(iterations = 5, time = 1)
// A fixed, pre-touched heap: otherwise heap growth makes later iterations fault in fresh pages.
@Fork(
    value = 1,
    jvmArgsAppend = {"-Xms2g", "-Xmx2g", "-XX:+AlwaysPreTouch"})
@State(Scope.Benchmark)
public class BumpyGlassBenchmark {
  private Weaver weaver;
  private Path tree;

  @Setup
  public void setUp() throws IOException {
    weaver = new Weaver(AtomLibrary.standard().library());
    tree = Path.of(System.getProperty("weaver.root", "."), "examples/bumpy-glass/bumpy-glass.tree");
  }

  @Benchmark
  public String bumpyGlass() {
    return SyntheticTreeBenchmark.check(weaver.weave(WeaveRequest.of(tree)));
  }
}
