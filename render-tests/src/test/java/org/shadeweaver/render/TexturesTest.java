package org.shadeweaver.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;

class TexturesTest {
  @TempDir Path dir;

  @Test
  void majorAxesSelectTheirFacesAtTheCentre() {
    double[][] axes = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int face = 0; face < 6; face++) {
      double[] a = axes[face];
      assertArrayEquals(
          new double[] {face, 0.5, 0.5},
          CubeFaces.lookup(a[0], a[1], a[2]),
          1e-12,
          CubeFaces.NAMES[face]);
    }
  }

  @Test
  void faceOrientationsFollowVulkan() {
    // On the side faces up (+Y) is the top row (t = 0).
    assertTrue(CubeFaces.lookup(1, 0.5, 0)[2] < 0.5);
    assertTrue(CubeFaces.lookup(0, 0.5, 1)[2] < 0.5);
    assertTrue(CubeFaces.lookup(0, 0.5, -1)[2] < 0.5);
    // +X face: s grows toward -Z; +Z face: s grows toward +X; -Z face: toward -X.
    assertTrue(CubeFaces.lookup(1, 0, -0.5)[1] > 0.5);
    assertTrue(CubeFaces.lookup(0.5, 0, 1)[1] > 0.5);
    assertTrue(CubeFaces.lookup(-0.5, 0, -1)[1] > 0.5);
    // +Y face: s toward +X, t toward +Z (its top row looks toward -Z).
    assertArrayEquals(new double[] {2, 0.75, 0.75}, CubeFaces.lookup(0.5, 1, 0.5), 1e-12);
    assertArrayEquals(new double[] {3, 0.75, 0.25}, CubeFaces.lookup(0.5, -1, 0.5), 1e-12);
    for (int face = 0; face < 6; face++) {
      for (double s = 0.05; s < 1; s += 0.3) {
        for (double t = 0.05; t < 1; t += 0.3) {
          double[] d = CubeFaces.direction(face, s, t);
          assertArrayEquals(new double[] {face, s, t}, CubeFaces.lookup(d[0], d[1], d[2]), 1e-12);
        }
      }
    }
  }

  @Test
  void skyIsUpAndGroundIsDown() {
    Texture sky = TextureGenerator.sky(16);
    assertEquals(6, sky.layers());
    float[] zenith = sky.texel(2, 8, 8);
    float[] nadir = sky.texel(3, 8, 8);
    assertTrue(zenith[2] > zenith[0] && zenith[2] > 0.6, "blue zenith on the +Y face");
    assertTrue(nadir[2] < 0.4, "dark ground on the -Y face");
    float[] sideTop = sky.texel(4, 8, 0);
    float[] sideBottom = sky.texel(4, 8, 15);
    assertTrue(sideTop[2] > sideBottom[2], "+Z face: sky in row 0, ground in the last row");
  }

  @Test
  void generatorsTileAndStayInRange() {
    Texture h = TextureGenerator.bumps(64, 20, 3, 0.1);
    float max = 0;
    for (int i = 0; i < h.rgba().length; i++) {
      assertTrue(h.rgba()[i] >= 0 && h.rgba()[i] <= 1);
      max = Math.max(max, h.rgba()[i]);
    }
    assertEquals(1, max, 1e-6);
    assertArrayEquals(h.rgba(), TextureGenerator.bumps(64, 20, 3, 0.1).rgba(), "deterministic");
    Texture n = TextureGenerator.normalsFrom(h, 4);
    for (int y = 0; y < 64; y++) {
      for (int x = 0; x < 64; x++) {
        float[] t = n.texel(0, x, y);
        double[] v = {t[0] * 2 - 1, t[1] * 2 - 1, t[2] * 2 - 1};
        assertEquals(1, Vectors.length(v), 1e-5);
        assertTrue(v[2] > 0);
        assertEquals(h.texel(0, x, y)[0], t[3]);
      }
    }
    // A ramp rising along +u tilts the normal toward -u, one rising along +v toward -v.
    Texture ramp = Texture.blank(8, 8, 1);
    for (int y = 0; y < 8; y++) {
      for (int x = 0; x < 8; x++) ramp.set(0, x, y, y * 0.1, 0, 0, 1);
    }
    float[] tilted = TextureGenerator.normalsFrom(ramp, 1).texel(0, 3, 3);
    assertEquals(0.5, tilted[0], 1e-6);
    assertTrue(tilted[1] < 0.5);
    Texture c = TextureGenerator.checker(8, 2, new double[] {1, 0, 0}, new double[] {0, 0, 1});
    assertArrayEquals(new float[] {1, 0, 0, 1}, c.texel(0, 0, 0));
    assertArrayEquals(new float[] {0, 0, 1, 1}, c.texel(0, 4, 0));
    assertArrayEquals(new float[] {1, 0, 0, 1}, c.texel(0, 7, 7));
  }

  @Test
  void wvtexLayout() {
    Texture t = Texture.solid(true, 0.25, 0.5, 0.75, 1);
    ByteBuffer b = ByteBuffer.wrap(t.toBytes()).order(ByteOrder.LITTLE_ENDIAN);
    assertEquals(
        "WVTEX1\0\0", new String(t.toBytes(), 0, 8, java.nio.charset.StandardCharsets.US_ASCII));
    assertEquals(1, b.getInt(8));
    assertEquals(1, b.getInt(12));
    assertEquals(6, b.getInt(16));
    assertEquals(20 + 6 * 16, t.toBytes().length);
    assertEquals(0.75f, b.getFloat(20 + 16 * 5 + 8));
  }

  @Test
  void pngIsStoredBottomRowFirstAndDecodedFromSrgb() throws Exception {
    BufferedImage image = new BufferedImage(2, 2, BufferedImage.TYPE_INT_ARGB);
    image.setRGB(0, 0, 0xffff0000);
    image.setRGB(1, 0, 0xffff0000);
    image.setRGB(0, 1, 0x80bcbcbc);
    image.setRGB(1, 1, 0x80bcbcbc);
    ImageIO.write(image, "png", dir.resolve("p.png").toFile());
    Diagnostics d = new Diagnostics();
    Scene s =
        new SceneParser(d)
            .parse(
                new SourceFile(
                    "p.scene",
                    "mesh plane\ntexture a = png p.png\ntexture b = png p.png srgb=0\n"
                        + "texture c = png missing.png\n"),
                dir);
    Map<String, Texture> built = new HashMap<>();
    Texture a = TextureGenerator.make(s.textures().get("a"), built, dir, d);
    float[] bottom = a.texel(0, 0, 0);
    assertEquals(Srgb.decode(188 / 255.0), bottom[0], 1e-6);
    assertEquals(0.5, bottom[0], 0.003);
    assertEquals(128 / 255.0, bottom[3], 1e-6);
    assertArrayEquals(new float[] {1, 0, 0, 1}, a.texel(0, 1, 1));
    Texture b = TextureGenerator.make(s.textures().get("b"), built, dir, d);
    assertEquals(188 / 255.0, b.texel(0, 0, 0)[0], 1e-6);
    assertNull(TextureGenerator.make(s.textures().get("c"), built, dir, d));
    assertEquals("S009", d.list().get(0).code().code());
    assertEquals(4, d.list().get(0).position().line());
  }
}
