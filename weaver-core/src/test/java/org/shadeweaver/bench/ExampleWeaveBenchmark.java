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
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.emit.Profile;

/**
 * Weave time in-process of each example of the gallery (its tree file, and the effect files it
 * imports, read each time), in two settings: {@code glsl110} fragment stage only (what {@link
 * BumpyGlassBenchmark} measures) and {@code vulkan} with the vertex stage (what is rendered). Run
 * by {@code scripts/bench-report}.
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
public class ExampleWeaveBenchmark {
  @Param({
    "anisotropic",
    "blinn-phong",
    "bump-mapping",
    "bumpy-glass",
    "lambert",
    "parallax-mapping",
    "parallax-phong",
    "projective-shadow",
    "refraction",
    "two-lights"
  })
  public String example;

  /** {@code glsl110-fragment} or {@code vulkan-both}. */
  @Param({"glsl110-fragment", "vulkan-both"})
  public String stages;

  private Weaver weaver;
  private WeaveRequest request;

  @Setup
  public void setUp() throws IOException {
    weaver = new Weaver(AtomLibrary.standard().library());
    Path tree =
        Path.of(System.getProperty("weaver.root", "."), "examples", example, example + ".tree");
    request =
        stages.equals("vulkan-both")
            ? WeaveRequest.of(tree).withProfile(Profile.VULKAN).withVertexStage(true)
            : WeaveRequest.of(tree);
  }

  @Benchmark
  public String weave() {
    WeaveResult r = weaver.weave(request);
    String glsl = SyntheticTreeBenchmark.check(r);
    return r.vertex() == null ? glsl : glsl + r.vertex().glsl();
  }
}
