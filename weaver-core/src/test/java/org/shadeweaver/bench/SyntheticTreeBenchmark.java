package org.shadeweaver.bench;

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
import org.shadeweaver.RandomTrees;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;

/**
 * Weave time in-process of synthetic random trees of growing size over the standard library (parse,
 * check, sort, rename, match, assemble, write GLSL). Run by {@code scripts/bench}.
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
public class SyntheticTreeBenchmark {
  @Param({"100", "1000", "10000", "100000"})
  public int nodes;

  private Weaver weaver;
  private String synthetic;

  @Setup
  public void setUp() {
    AtomLibrary library = AtomLibrary.standard().library();
    weaver = new Weaver(library);
    synthetic = RandomTrees.generate(library, 7, nodes, 6);
  }

  @Benchmark
  public String synthetic() {
    return check(weaver.weave(WeaveRequest.of("synthetic.tree", synthetic)));
  }

  static String check(WeaveResult r) {
    if (!r.succeeded()) throw new IllegalStateException(r.diagnostics().toString());
    return r.glsl();
  }
}
