package org.shadeweaver.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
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
 * Weave time in-process: the bumpy glass example, and synthetic random trees of growing size
 * over the standard library (parse, check, sort, rename, match, assemble, write GLSL). Run by
 * {@code scripts/bench}.
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
@State(Scope.Benchmark)
public class WeaveBenchmark {
  @Param({"100", "1000", "10000", "100000"})
  public int nodes;

  private Weaver weaver;
  private String bumpyGlass;
  private String synthetic;

  @Setup
  public void setUp() throws IOException {
    AtomLibrary library = AtomLibrary.standard().library();
    weaver = new Weaver(library);
    bumpyGlass = Files.readString(Path.of(System.getProperty("weaver.root", "."),
        "examples/bumpy-glass/bumpy-glass-single.tree"));
    synthetic = RandomTrees.generate(library, 7, nodes, 6);
  }

  @Benchmark
  public String bumpyGlass() {
    return check(weaver.weave(WeaveRequest.of("bumpy-glass.tree", bumpyGlass)));
  }

  @Benchmark
  public String synthetic() {
    return check(weaver.weave(WeaveRequest.of("synthetic.tree", synthetic)));
  }

  private static String check(WeaveResult r) {
    if (!r.succeeded()) throw new IllegalStateException(r.diagnostics().toString());
    return r.glsl();
  }
}
