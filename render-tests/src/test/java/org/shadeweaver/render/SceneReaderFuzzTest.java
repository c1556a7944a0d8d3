package org.shadeweaver.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Named;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;

/**
 * Fuzzes the scene reader: any bytes as a scene file in {@code examples/}. Nothing may throw; a
 * scene that fails has an error at a line of the file, and every diagnostic is one short line; a
 * scene that parses has every matrix the renderer can bind (both ways between object, world, eye
 * and clip space, and the projector's) finite in float, an image within its limits and a finite
 * background. Seeds: every scene of the repository (the examples, the hard cases, the bad scenes,
 * the CLI's tests) and one with every statement. Tests run from the repository root. {@code
 * scripts/fuzz scenes} fuzzes.
 */
class SceneReaderFuzzTest {
  private static final AtomicInteger RUNS = new AtomicInteger();
  private static final String PATH = "examples/fuzz.scene";
  private static final List<Path> ROOTS =
      List.of(
          Path.of("examples"),
          Path.of("render-tests/src/test/resources"),
          Path.of("weaver-cli/src/test/resources"));

  /** Every statement and parameter once, so mutations start from each. */
  private static final String EVERY_STATEMENT =
      """
      mesh torus major=1.5 minor=0.25 segments=16 rings=8
      model translate=0,1,0 rotate=0,30,0 scale=2,1,1
      camera eye=0,0.6,3.2 target=0,0,0 up=0,1,0 fov=40 near=0.1 far=50
      light position=2,3,2.5 color=1,0.9,0.8
      projector eye=2,4,2 target=0,0,0 up=0,1,0 fov=50 near=0.5 far=20
      uniform etaRatio = 0.66
      uniform diffuseColor=0.8,0.2,0.1
      texture heightTex = bumps size=64 count=10 seed=3 radius=0.1
      texture normalMap = normals-from heightTex strength=4
      texture grid = checker size=32 squares=4 a=1,1,1 b=0,0,0
      texture evtCubeMap = sky size=16
      texture photo = png "some dir/photo.png" srgb=0
      shadow shadowMap size=512
      background 0.1,0.1,0.12,1
      image width=320 height=200
      unitary W2E, T2O
      """;

  static List<Path> sceneFiles() {
    List<Path> out = new ArrayList<>();
    for (Path root : ROOTS) {
      try (Stream<Path> walk = Files.walk(root)) {
        walk.filter(p -> p.toString().endsWith(".scene")).sorted().forEach(out::add);
      } catch (IOException e) {
        throw new UncheckedIOException(e);
      }
    }
    return out;
  }

  static Stream<Arguments> seeds() {
    List<Arguments> out = new ArrayList<>();
    for (Path p : sceneFiles()) {
      try {
        out.add(Arguments.of(Named.of(p.toString(), Files.readAllBytes(p))));
      } catch (IOException e) {
        throw new UncheckedIOException(e);
      }
    }
    out.add(
        Arguments.of(
            Named.of("every statement", EVERY_STATEMENT.getBytes(StandardCharsets.UTF_8))));
    return out.stream();
  }

  @MethodSource("seeds")
  @FuzzTest(maxDuration = "10m")
  void sceneReader(byte[] input) {
    RUNS.incrementAndGet();
    Diagnostics diagnostics = new Diagnostics();
    SourceFile file = SourceFile.fromBytes(PATH, input, diagnostics);
    Scene scene =
        file == null ? null : new SceneParser(diagnostics).parse(file, Path.of("examples"));
    List<Diagnostic> list = diagnostics.list();
    for (Diagnostic d : list) {
      String text = d.format();
      assertFalse(d.headline().contains("\n"), text);
      assertTrue(text.length() < 2_000, () -> "a long diagnostic: " + text.length());
      assertFalse(d.code().category() == DiagnosticCode.Category.INTERNAL, text);
      if (!d.isError()) continue;
      assertEquals(PATH, d.position().path(), text);
      assertTrue(d.position().line() >= 1 && d.position().column() >= 1, text);
    }
    if (scene == null) {
      assertTrue(diagnostics.hasErrors(), "a scene refused without an error");
      return;
    }
    assertFalse(diagnostics.hasErrors(), () -> "a scene with errors: " + list);
    usable(scene);
  }

  /** What the renderer computes from a scene before it builds anything is finite in float. */
  private static void usable(Scene scene) {
    SceneBinder binder = new SceneBinder(scene, new Diagnostics());
    for (String from : List.of("O", "W", "E", "C")) {
      for (String to : List.of("O", "W", "E", "C")) {
        Mat4 m = binder.transform(from, to);
        assertNotNull(m);
        assertTrue(SceneGeometry.fitsFloat(m), () -> from + "2" + to + " " + m);
        if (!from.equals(to)) assertTrue(SceneGeometry.fitsFloat(m.inverseTranspose()));
      }
    }
    if (scene.projector() != null) {
      for (String to : List.of("E", "C", "T")) {
        assertTrue(SceneGeometry.fitsFloat(binder.projectorMatrix(to)), "projector to " + to);
      }
    }
    assertTrue(scene.width() >= 1 && scene.width() <= SceneParameter.MAX_COUNT);
    assertTrue(scene.height() >= 1 && scene.height() <= SceneParameter.MAX_COUNT);
    for (double c : scene.background()) assertTrue(Float.isFinite((float) c));
  }

  @AfterAll
  static void everySeedRan() {
    int seeds = sceneFiles().size() + 1;
    assertTrue(seeds > 25 && RUNS.get() >= seeds, "ran " + RUNS.get() + " of " + seeds + " seeds");
  }
}
