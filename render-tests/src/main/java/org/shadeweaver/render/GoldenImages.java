package org.shadeweaver.render;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import javax.imageio.ImageIO;

/**
 * Compares a render with a golden PNG in 8-bit sRGB, as the PNGs hold them. Lavapipe gives the same
 * bits run after run on one machine kind but not across CPU feature sets, so the threshold is tight
 * but not zero: a render matches when no channel of any pixel differs by more than {@link
 * #MAX_DIFFERENCE}/255 and at most {@link #MAX_FRACTION} of the pixels differ by more than {@link
 * #TOLERANCE}/255 (Filament's render tests allow 5/255 on 0.1% of pixels).
 */
public final class GoldenImages {
  /** The difference, out of 255, a pixel's channel may have without counting as different. */
  public static final int TOLERANCE = 2;

  /** The fraction of pixels that may differ by more than {@link #TOLERANCE}. */
  public static final double MAX_FRACTION = 0.001;

  /** The largest difference, out of 255, any channel may have. */
  public static final int MAX_DIFFERENCE = 16;

  private GoldenImages() {}

  /**
   * How two images differ.
   *
   * @param width the images' width
   * @param height the images' height
   * @param maxDifference the largest channel difference, out of 255
   * @param pixelsOverTolerance the pixels with a channel over {@link #TOLERANCE}
   * @param rmse the root-mean-square channel difference, out of 255
   * @param sizeMismatch whether the sizes differ, so nothing else was compared
   */
  public record Difference(
      int width,
      int height,
      int maxDifference,
      long pixelsOverTolerance,
      double rmse,
      boolean sizeMismatch) {
    /** {@return whether the images match within the tolerances} */
    public boolean matches() {
      return !sizeMismatch
          && maxDifference <= MAX_DIFFERENCE
          && pixelsOverTolerance <= MAX_FRACTION * width * height;
    }

    @Override
    public String toString() {
      if (sizeMismatch) return "the sizes differ";
      return String.format(
          java.util.Locale.ROOT,
          "max difference %d/255, %d pixels over %d/255 (%.3f%%, limit %.1f%%), RMSE %.3f/255",
          maxDifference,
          pixelsOverTolerance,
          TOLERANCE,
          100.0 * pixelsOverTolerance / (width * height),
          100 * MAX_FRACTION,
          rmse);
    }
  }

  /**
   * {@return the image in a PNG file}
   *
   * @param png the file
   * @throws IOException when it cannot be read or is not an image
   */
  public static BufferedImage read(Path png) throws IOException {
    BufferedImage image = ImageIO.read(png.toFile());
    if (image == null) throw new IOException("not an image: " + png);
    return image;
  }

  /**
   * {@return how {@code actual} differs from {@code expected}, channel by channel}
   *
   * @param expected the golden
   * @param actual the render
   */
  public static Difference compare(BufferedImage expected, BufferedImage actual) {
    int w = expected.getWidth();
    int h = expected.getHeight();
    if (w != actual.getWidth() || h != actual.getHeight())
      return new Difference(w, h, 255, (long) w * h, 255, true);
    int max = 0;
    long over = 0;
    double sum = 0;
    for (int y = 0; y < h; y++) {
      for (int x = 0; x < w; x++) {
        int a = expected.getRGB(x, y);
        int b = actual.getRGB(x, y);
        int worst = 0;
        for (int shift = 0; shift <= 24; shift += 8) {
          int d = Math.abs(((a >>> shift) & 0xff) - ((b >>> shift) & 0xff));
          worst = Math.max(worst, d);
          sum += d * (double) d;
        }
        max = Math.max(max, worst);
        if (worst > TOLERANCE) over++;
      }
    }
    return new Difference(w, h, max, over, Math.sqrt(sum / (4.0 * w * h)), false);
  }

  /**
   * The difference amplified (x16, clamped) for the report, so small errors are visible.
   *
   * @param expected the golden
   * @param actual the render
   * @return the amplified difference
   */
  public static BufferedImage amplified(BufferedImage expected, BufferedImage actual) {
    int w = Math.min(expected.getWidth(), actual.getWidth());
    int h = Math.min(expected.getHeight(), actual.getHeight());
    BufferedImage out = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
    for (int y = 0; y < h; y++) {
      for (int x = 0; x < w; x++) {
        int a = expected.getRGB(x, y);
        int b = actual.getRGB(x, y);
        int rgb = 0;
        for (int shift = 0; shift <= 16; shift += 8) {
          int d = Math.min(255, 16 * Math.abs(((a >>> shift) & 0xff) - ((b >>> shift) & 0xff)));
          rgb |= d << shift;
        }
        out.setRGB(x, y, rgb);
      }
    }
    return out;
  }
}
