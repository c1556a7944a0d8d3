package org.shadeweaver.render;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;

/**
 * A float RGBA image as the harness writes it ({@link HarnessInterface#IMAGE}: magic, width,
 * height, then rows top to bottom of linear RGBA float32, little endian), and its PNG encoding:
 * each channel clamped to [0, 1] (NaN to 0) and the colour channels encoded with the sRGB transfer
 * function ({@link Srgb}), alpha kept linear, 8 bits a channel, rounded to nearest.
 *
 * @param width pixels a row
 * @param height rows
 * @param rgba the pixels, linear RGBA floats, rows top to bottom
 */
public record RenderedImage(int width, int height, float[] rgba) {
  /**
   * Checks the size against the pixel array.
   *
   * @param width pixels a row
   * @param height rows
   * @param rgba the pixels, linear RGBA floats, rows top to bottom
   */
  public RenderedImage {
    if (width < 1 || height < 1 || rgba.length != width * height * 4) {
      throw new IllegalArgumentException("image size and texels disagree");
    }
  }

  /**
   * Reads an image file; IOException naming what is wrong with it.
   *
   * @param file the harness's image file
   * @return the image
   * @throws IOException when the file cannot be read or is malformed
   */
  public static RenderedImage read(Path file) throws IOException {
    HarnessInterface.Header format = HarnessInterface.IMAGE;
    byte[] bytes = Files.readAllBytes(file);
    if (!format.matches(bytes)) {
      throw new IOException(file + ": not a " + format.label() + " image");
    }
    long w = format.field(bytes, "width");
    long h = format.field(bytes, "height");
    long size = format.headerBytes() + w * h * HarnessInterface.TEXEL_BYTES;
    if (w == 0 || h == 0 || size != bytes.length) {
      throw new IOException(
          file
              + ": a "
              + w
              + "x"
              + h
              + " image needs "
              + size
              + " bytes, the file has "
              + bytes.length);
    }
    ByteBuffer b = ByteBuffer.wrap(bytes).order(ByteOrder.LITTLE_ENDIAN);
    float[] rgba = new float[(int) (w * h * 4)];
    b.position(format.headerBytes());
    b.asFloatBuffer().get(rgba);
    return new RenderedImage((int) w, (int) h, rgba);
  }

  /**
   * The pixel at column x, row y (row 0 at the top), linear RGBA.
   *
   * @param x the column
   * @param y the row, 0 at the top
   * @return linear RGBA
   */
  public float[] pixel(int x, int y) {
    float[] out = new float[4];
    System.arraycopy(rgba, (y * width + x) * 4, out, 0, 4);
    return out;
  }

  /**
   * How many floats are NaN or infinite.
   *
   * @return the count
   */
  public int nonFiniteCount() {
    int n = 0;
    for (float f : rgba) if (!Float.isFinite(f)) n++;
    return n;
  }

  /**
   * The sRGB-encoded 8-bit picture, with alpha ({@code TYPE_INT_ARGB}) or without.
   *
   * @param alpha whether to keep alpha
   * @return the picture
   */
  public BufferedImage toBufferedImage(boolean alpha) {
    BufferedImage image =
        new BufferedImage(
            width, height, alpha ? BufferedImage.TYPE_INT_ARGB : BufferedImage.TYPE_INT_RGB);
    for (int y = 0; y < height; y++) {
      for (int x = 0; x < width; x++) {
        int i = (y * width + x) * 4;
        int r = Srgb.encode8(rgba[i]);
        int g = Srgb.encode8(rgba[i + 1]);
        int b = Srgb.encode8(rgba[i + 2]);
        float av = rgba[i + 3];
        int a = Float.isNaN(av) ? 0 : Math.round(Math.min(1, Math.max(0, av)) * 255);
        image.setRGB(x, y, (alpha ? a : 0xff) << 24 | r << 16 | g << 8 | b);
      }
    }
    return image;
  }

  /**
   * Writes the PNG; RGB without {@code alpha}, else RGBA.
   *
   * @param file where to write it
   * @param alpha whether to keep alpha
   * @throws IOException when it cannot be written
   */
  public void writePng(Path file, boolean alpha) throws IOException {
    if (!ImageIO.write(toBufferedImage(alpha), "png", file.toFile())) {
      throw new IOException("no PNG writer in javax.imageio");
    }
  }
}
