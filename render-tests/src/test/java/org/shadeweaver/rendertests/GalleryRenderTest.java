package org.shadeweaver.rendertests;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.render.GoldenRun;
import org.shadeweaver.render.RenderJob;
import org.shadeweaver.render.RenderedImage;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.Diagnostics;

/**
 * The gallery on lavapipe, under the Khronos validation layer (any validation message fails the
 * harness, and so the test): every example matches its golden image with zero non-finite pixels,
 * runs the same code as {@code weaver golden}, and the woven and hand-written shaders give the same
 * picture. The harness must be built (scripts/test builds it first); a missing harness or Vulkan
 * device fails, never skips.
 */
class GalleryRenderTest {
  static final Path EXAMPLES = Path.of("examples");
  static final Weaver WEAVER = new Weaver(AtomLibrary.standard().library());
  static final RenderJob.Options OPTIONS =
      new RenderJob.Options(RenderJob.defaultHarness(), 0, 0, 1, true);

  @Test
  void everyExampleWithASceneHasAGoldenImage() throws IOException {
    List<String> missing = new ArrayList<>();
    try (Stream<Path> dirs = Files.list(EXAMPLES)) {
      for (Path d : dirs.filter(Files::isDirectory).sorted().toList()) {
        String n = d.getFileName().toString();
        if (Files.exists(d.resolve("scene.scene"))
            && Files.exists(d.resolve(n + ".tree"))
            && !Files.exists(d.resolve("golden").resolve(n + ".png"))) {
          missing.add(n);
        }
      }
    }
    assertEquals(List.of(), missing, "make them with: weaver-cli/weaver golden examples --update");
  }

  @Test
  void everyExampleMatchesItsGoldenImage() throws IOException {
    Path report = Path.of("render-tests/target/golden-report");
    GoldenRun.Report r = GoldenRun.run(WEAVER, EXAMPLES, false, OPTIONS, report);
    assertFalse(r.results().isEmpty());
    StringBuilder failures = new StringBuilder();
    for (GoldenRun.Result x : r.results()) {
      if (!x.passed())
        failures.append('\n').append(x.c().name()).append(": ").append(GoldenRun.summary(x));
    }
    assertTrue(
        failures.length() == 0,
        "golden images differ (report: "
            + report.resolve("index.html")
            + "; rendered with "
            + r.driver()
            + ", goldens made with "
            + r.goldenDriver()
            + "):"
            + failures);
    for (GoldenRun.Result x : r.results()) assertEquals(0, x.nonFinite(), x.c().name());
  }

  /**
   * Woven against hand-written, same scene: the math is the same, so every channel agrees to 1/255.
   * view-space-bump is left out by design: it has no tree, and its reference reads two more
   * matrices (view-space lighting) than any woven shader's interface gives.
   */
  @TestFactory
  Stream<DynamicTest> wovenAndHandWrittenShadersRenderAlike() throws IOException {
    List<DynamicTest> tests = new ArrayList<>();
    try (Stream<Path> dirs = Files.list(EXAMPLES)) {
      for (Path d : dirs.filter(Files::isDirectory).sorted().toList()) {
        String n = d.getFileName().toString();
        Path tree = d.resolve(n + ".tree");
        Path reference = d.resolve("reference.frag");
        Path scene = d.resolve("scene.scene");
        if (!Files.exists(tree) || !Files.exists(reference) || !Files.exists(scene)) continue;
        tests.add(
            DynamicTest.dynamicTest(
                n,
                () -> {
                  Diagnostics diagnostics = new Diagnostics();
                  Path work = Path.of("render-tests/target/compare").resolve(n);
                  RenderJob.Outcome o =
                      RenderJob.render(WEAVER, tree, scene, reference, OPTIONS, work, diagnostics);
                  assertNotNull(
                      o,
                      () ->
                          diagnostics.list().stream().map(Diagnostic::format).toList().toString());
                  RenderedImage a = o.woven().image();
                  RenderedImage b = o.reference().image();
                  assertEquals(0, a.nonFiniteCount());
                  assertEquals(0, b.nonFiniteCount());
                  double max = 0;
                  for (int i = 0; i < a.rgba().length; i++)
                    max = Math.max(max, Math.abs(a.rgba()[i] - b.rgba()[i]));
                  assertTrue(max <= 1.0 / 255, n + ": woven and hand-written differ by " + max);
                }));
      }
    }
    assertTrue(tests.size() >= 8);
    return tests.stream();
  }
}
