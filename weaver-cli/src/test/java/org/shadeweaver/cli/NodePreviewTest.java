package org.shadeweaver.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.function.UnaryOperator;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.render.RenderedImage;

/**
 * Node previews rendered on lavapipe: each node's value as the pixel colour, through the preview
 * atom its type chooses. Checked on the float image the harness writes (the shader's own values).
 */
class NodePreviewTest {
  private static final Path LAMBERT = Path.of("../examples/lambert/lambert.tree");
  private static final Path LAMBERT_SCENE = Path.of("../examples/lambert/scene.scene");
  private static final Path GLASS = Path.of("../examples/bumpy-glass/bumpy-glass.tree");
  private static final Path GLASS_SCENE = Path.of("../examples/bumpy-glass/scene.scene");
  private static final float[] LAMBERT_BACKGROUND = {0.1f, 0.1f, 0.12f};
  private static Weaver weaver;

  @TempDir Path tmp;

  @BeforeAll
  static void harness() {
    System.setProperty("weaver.render", "../render-tests/harness/build/weaver-render");
    weaver = new Weaver(AtomLibrary.standard().library());
  }

  private RenderedImage preview(Path tree, Path scene, String node) throws IOException {
    NodePreviews.Preview p =
        NodePreviews.render(
            weaver,
            tree,
            scene,
            node,
            64,
            64,
            null,
            UnaryOperator.identity(),
            tmp.resolve(node == null ? "whole" : node));
    assertTrue(p.errors().isEmpty(), p.errors().toString());
    return p.image();
  }

  /** The pixels the object covers: every one whose colour is not the background. */
  private static int covered(RenderedImage image, float[] background, PixelCheck check) {
    int count = 0;
    for (int y = 0; y < image.height(); y++) {
      for (int x = 0; x < image.width(); x++) {
        float[] p = image.pixel(x, y);
        if (Math.abs(p[0] - background[0])
                + Math.abs(p[1] - background[1])
                + Math.abs(p[2] - background[2])
            < 1e-6) continue;
        check.pixel(x, y, p);
        count++;
      }
    }
    return count;
  }

  interface PixelCheck {
    void pixel(int x, int y, float[] rgba);
  }

  @Test
  void theOutputsPreviewIsTheRenderItself() throws IOException {
    RenderedImage asNode = preview(LAMBERT, LAMBERT_SCENE, "lit");
    RenderedImage whole = preview(LAMBERT, LAMBERT_SCENE, null);
    assertArrayEquals(whole.rgba(), asNode.rgba());
  }

  @Test
  void aScalarIsGrey() throws IOException {
    RenderedImage fresnel = preview(GLASS, GLASS_SCENE, "reflection.fresnel");
    float[] corner = fresnel.pixel(0, 0);
    int n =
        covered(
            fresnel,
            corner,
            (x, y, p) -> {
              assertEquals(p[0], p[1], 0f, "grey at " + x + "," + y);
              assertEquals(p[0], p[2], 0f, "grey at " + x + "," + y);
            });
    assertTrue(n > 64 * 64 / 4, "the sphere covers a good part of the image: " + n);
  }

  @Test
  void aTextureCoordinateIsRedGreen() throws IOException {
    RenderedImage uv = preview(GLASS, GLASS_SCENE, "parallax.parallax");
    float[] corner = uv.pixel(0, 0);
    float[] range = {1, 0, 1, 0};
    int n =
        covered(
            uv,
            corner,
            (x, y, p) -> {
              assertEquals(0f, p[2], 0f, "no blue at " + x + "," + y);
              range[0] = Math.min(range[0], p[0]);
              range[1] = Math.max(range[1], p[0]);
              range[2] = Math.min(range[2], p[1]);
              range[3] = Math.max(range[3], p[1]);
            });
    assertTrue(n > 64 * 64 / 4);
    assertTrue(range[1] - range[0] > 0.3 && range[3] - range[2] > 0.3, "u and v vary");
  }

  @Test
  void aUnitNormalDecodesToUnitLength() throws IOException {
    Path tree = Path.of("src/test/resources/trees/preview-normal.tree");
    RenderedImage normal = preview(tree, LAMBERT_SCENE, "n");
    int n =
        covered(
            normal,
            LAMBERT_BACKGROUND,
            (x, y, p) -> {
              double nx = 2 * p[0] - 1, ny = 2 * p[1] - 1, nz = 2 * p[2] - 1;
              assertEquals(1.0, Math.sqrt(nx * nx + ny * ny + nz * nz), 1e-3, x + "," + y);
            });
    assertTrue(n > 64 * 64 / 4);
  }

  @Test
  void aColourIsItselfAndADirectionIsHalfPlusHalf() throws IOException {
    WeaveResult woven = weaver.weave(WeaveRequest.of(LAMBERT).withOutput("light"));
    assertTrue(woven.succeeded(), woven.diagnostics().toString());
    assertTrue(woven.glsl().contains("coercion PreviewDirection"), woven.glsl());
    WeaveResult colour = weaver.weave(WeaveRequest.of(LAMBERT).withOutput("diffuse"));
    assertTrue(colour.glsl().contains("coercion ColorToRgba"));
    assertTrue(!colour.glsl().contains("Preview"), "a colour needs no preview atom");
    RenderedImage diffuse = preview(LAMBERT, LAMBERT_SCENE, "diffuse");
    // Albedo 0.8, 0.3, 0.2 times max(N.L, 0): every channel in that ratio.
    covered(
        diffuse,
        LAMBERT_BACKGROUND,
        (x, y, p) -> {
          assertEquals(p[0] * 0.3f / 0.8f, p[1], 1e-5f);
          assertEquals(p[0] * 0.2f / 0.8f, p[2], 1e-5f);
        });
  }

  @Test
  void anUnknownNodeIsAUsageError() throws IOException {
    WeaveResult unknown = weaver.weave(WeaveRequest.of(LAMBERT).withOutput("nothing"));
    assertNull(unknown.glsl());
    assertEquals("U005", unknown.errors().get(0).code().code());
    Path png = tmp.resolve("x.png");
    WeaveResult sampler = weaver.weave(WeaveRequest.of(GLASS).withOutput("parallax.normals"));
    assertTrue(sampler.succeeded(), "a normal map's normal has a preview");
    assertEquals(
        Main.USAGE,
        cli(
            "render",
            LAMBERT.toString(),
            "--scene",
            LAMBERT_SCENE.toString(),
            "-o",
            png.toString(),
            "--node",
            "nothing"));
    assertTrue(!Files.exists(png), "nothing is written");
  }

  @Test
  void everyNodeGetsAThumbnail() throws IOException {
    Path dir = tmp.resolve("thumbs");
    assertEquals(
        0,
        cli(
            "render",
            LAMBERT.toString(),
            "--scene",
            LAMBERT_SCENE.toString(),
            "--nodes",
            dir.toString(),
            "--size",
            "32x32"));
    for (String id : List.of("light", "diffuse", "lit")) {
      java.awt.image.BufferedImage png =
          javax.imageio.ImageIO.read(dir.resolve(id + ".png").toFile());
      assertNotNull(png, id);
      assertEquals(32, png.getWidth());
    }
    try (var files = Files.list(dir)) {
      assertEquals(3, files.count());
    }
  }

  private static int cli(String... args) {
    ByteArrayOutputStream err = new ByteArrayOutputStream();
    int code =
        Main.run(
            args,
            new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8),
            new PrintStream(err, true, StandardCharsets.UTF_8));
    if (code != 0) System.err.println(err.toString(StandardCharsets.UTF_8));
    return code;
  }
}
