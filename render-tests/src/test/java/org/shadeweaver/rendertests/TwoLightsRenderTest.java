package org.shadeweaver.rendertests;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.render.RenderJob;
import org.shadeweaver.render.RenderedImage;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.Diagnostics;

/**
 * Two point lights from one set of atoms (examples/two-lights: the fill light's nodes bind {@code
 * lightPos_w} and {@code lightColor} to {@code fillPos} and {@code fillColor}), rendered on
 * lavapipe under the validation layer: the scene sets each light by name, with no default and no
 * warning, and each light lights its own side of the sphere: darkening one changes that side only.
 */
class TwoLightsRenderTest {
  static final Path DIR = Path.of("examples/two-lights");
  static final Weaver WEAVER = new Weaver(AtomLibrary.standard().library());
  static final RenderJob.Options OPTIONS =
      new RenderJob.Options(RenderJob.defaultHarness(), 0, 0, 1, true);

  private static RenderedImage render(String scene, String name) throws IOException {
    Path work = Path.of("render-tests/target/two-lights").resolve(name);
    Files.createDirectories(work);
    Path scenePath = work.resolve("scene.scene");
    Files.writeString(scenePath, scene, StandardCharsets.UTF_8);
    Diagnostics diagnostics = new Diagnostics();
    RenderJob.Outcome o =
        RenderJob.render(
            WEAVER,
            DIR.resolve("two-lights.tree"),
            scenePath,
            (Path) null,
            OPTIONS,
            work,
            diagnostics);
    List<String> messages = diagnostics.list().stream().map(Diagnostic::format).toList();
    assertNotNull(o, messages.toString());
    assertEquals(List.of(), messages, "every uniform bound by the scene, nothing left over");
    assertTrue(o.weave().glsl().contains("fillColor * reflected"), "the fill node reads fillColor");
    assertEquals(0, o.woven().image().nonFiniteCount());
    return o.woven().image();
  }

  /** The mean of the blue and red channels over a small square around (x, y). */
  private static double[] around(RenderedImage image, int x, int y) {
    double[] sum = new double[3];
    int n = 0;
    for (int dy = -3; dy <= 3; dy++) {
      for (int dx = -3; dx <= 3; dx++) {
        float[] p = image.pixel(x + dx, y + dy);
        for (int c = 0; c < 3; c++) sum[c] += p[c];
        n++;
      }
    }
    for (int c = 0; c < 3; c++) sum[c] /= n;
    return sum;
  }

  @Test
  void eachLightIsSetByTheSceneAndLightsItsOwnSide() throws IOException {
    String scene = Files.readString(DIR.resolve("scene.scene"), StandardCharsets.UTF_8);
    RenderedImage both = render(scene, "both");
    RenderedImage noFill =
        render(
            scene.replace("uniform fillColor = 0.25,0.4,0.9", "uniform fillColor = 0,0,0"),
            "no-fill");
    RenderedImage noKey = render(scene.replace("color=1,0.85,0.7", "color=0,0,0"), "no-key");
    int w = both.width();
    int h = both.height();
    // The fill light is to the left (x = -3), the key light to the right (x = 2).
    double[] left = around(both, w * 14 / 100, h / 2);
    double[] right = around(both, w * 80 / 100, h / 2);
    double[] leftNoFill = around(noFill, w * 14 / 100, h / 2);
    double[] rightNoKey = around(noKey, w * 80 / 100, h / 2);
    double[] leftNoKey = around(noKey, w * 14 / 100, h / 2);
    assertTrue(left[2] - leftNoFill[2] > 0.1, "the fill light (blue) lights the left side");
    assertTrue(right[0] - rightNoKey[0] > 0.2, "the key light (warm) lights the right side");
    assertTrue(left[2] > left[0], "the left side is cool: the fill colour is bluish");
    assertTrue(right[0] > right[2], "the right side is warm: the key colour is reddish");
    assertTrue(
        Math.abs(left[2] - leftNoKey[2]) < 0.5 * (left[2] - leftNoFill[2]),
        "the left side is mostly the fill light's");
  }
}
