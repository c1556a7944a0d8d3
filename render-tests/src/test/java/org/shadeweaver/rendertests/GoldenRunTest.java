package org.shadeweaver.rendertests;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.shadeweaver.render.GoldenImages;
import org.shadeweaver.render.GoldenRun;

/** {@code weaver golden} on a user's folder: a match, a mismatch with its reports, an update. */
class GoldenRunTest {
  @TempDir Path dir;

  private Path copyLambert() throws IOException {
    Path ex = dir.resolve("lambert");
    Files.createDirectories(ex.resolve("golden"));
    Files.writeString(
        ex.resolve("lambert.tree"),
        """
        shader "Lambert"
        node light   = LightVector
        node diffuse = Lambert
        light -> diffuse
        """);
    Files.copy(Path.of("examples/lambert/scene.scene"), ex.resolve("scene.scene"));
    Files.copy(Path.of("examples/lambert/golden/lambert.png"), ex.resolve("golden/lambert.png"));
    return ex;
  }

  @Test
  void aMatchAMismatchWithItsReportsAndAnUpdate() throws IOException {
    Path ex = copyLambert();
    Path report = dir.resolve("report");
    GoldenRun.Report ok =
        GoldenRun.run(GalleryRenderTest.WEAVER, dir, false, GalleryRenderTest.OPTIONS, report);
    assertEquals(1, ok.results().size());
    assertTrue(ok.passed(), GoldenRun.summary(ok.results().get(0)));

    Path golden = ex.resolve("golden/lambert.png");
    BufferedImage image = GoldenImages.read(golden);
    for (int y = 100; y < 140; y++) for (int x = 100; x < 140; x++) image.setRGB(x, y, 0xff00ff);
    ImageIO.write(image, "png", golden.toFile());
    GoldenRun.Report bad =
        GoldenRun.run(GalleryRenderTest.WEAVER, dir, false, GalleryRenderTest.OPTIONS, report);
    assertFalse(bad.passed());
    assertTrue(
        GoldenRun.summary(bad.results().get(0)).startsWith("MISMATCH: max difference ")
            && GoldenRun.summary(bad.results().get(0)).contains(" 1600 pixels over 2/255"),
        GoldenRun.summary(bad.results().get(0)));
    assertTrue(Files.readString(report.resolve("index.html")).contains("MISMATCH"));
    assertTrue(Files.readString(report.resolve("junit.xml")).contains("failures=\"1\""));
    assertTrue(Files.exists(report.resolve("lambert.difference.png")));

    GoldenRun.Report updated =
        GoldenRun.run(GalleryRenderTest.WEAVER, dir, true, GalleryRenderTest.OPTIONS, report);
    assertTrue(updated.results().get(0).updated());
    assertTrue(Files.readString(dir.resolve(GoldenRun.DRIVER_FILE)).contains("llvmpipe"));
    assertTrue(
        GoldenRun.run(GalleryRenderTest.WEAVER, dir, false, GalleryRenderTest.OPTIONS, report)
            .passed());
  }
}
