package org.shadeweaver.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RenderedImageTest {
  @TempDir Path dir;

  @Test
  void srgbEncodingOfKnownValues() {
    assertEquals(0, Srgb.encode8(0));
    assertEquals(255, Srgb.encode8(1));
    assertEquals(188, Srgb.encode8(0.5));
    assertEquals(118, Srgb.encode8(0.18));
    assertEquals(13, Srgb.encode8(0.004));
    assertEquals(12.92 * 0.002, Srgb.encode(0.002), 1e-15);
    assertEquals(0.0031308 * 12.92, Srgb.encode(0.0031308), 1e-9);
    assertEquals(255, Srgb.encode8(7.5));
    assertEquals(0, Srgb.encode8(-1));
    assertEquals(0, Srgb.encode8(Double.NaN));
    for (int i = 0; i <= 255; i++) assertEquals(i, Srgb.encode8(Srgb.decode(i / 255.0)));
  }

  private Path image(int w, int h, float... rgba) throws IOException {
    ByteBuffer b = ByteBuffer.allocate(16 + rgba.length * 4).order(ByteOrder.LITTLE_ENDIAN);
    b.put("WVIMG1\0\0".getBytes(java.nio.charset.StandardCharsets.US_ASCII)).putInt(w).putInt(h);
    for (float f : rgba) b.putFloat(f);
    Path file = dir.resolve("i.rgba32f");
    Files.write(file, b.array());
    return file;
  }

  @Test
  void readsCountsNonFiniteAndWritesPng() throws IOException {
    RenderedImage img =
        RenderedImage.read(image(2, 1, 0.5f, 0, 1, 1, Float.NaN, 2, Float.POSITIVE_INFINITY, 0.5f));
    assertEquals(2, img.width());
    assertEquals(2, img.nonFiniteCount());
    assertEquals(0.5f, img.pixel(0, 0)[0]);
    Path png = dir.resolve("o.png");
    img.writePng(png, true);
    BufferedImage back = ImageIO.read(png.toFile());
    assertEquals(0xff_bc_00_ff, back.getRGB(0, 0));
    assertEquals(0x80_00_ff_ff, back.getRGB(1, 0));
    img.writePng(png, false);
    assertEquals(0xff_00_ff_ff, ImageIO.read(png.toFile()).getRGB(1, 0));
  }

  @Test
  void rejectsBadFiles() throws IOException {
    Path file = image(2, 2, 1, 1, 1, 1);
    assertThrows(IOException.class, () -> RenderedImage.read(file));
    Files.write(file, "WVMESH1\0xxxxxxxx".getBytes());
    assertThrows(IOException.class, () -> RenderedImage.read(file));
  }
}
