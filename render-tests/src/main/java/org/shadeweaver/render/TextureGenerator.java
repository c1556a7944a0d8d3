package org.shadeweaver.render;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.Random;
import javax.imageio.ImageIO;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;

/**
 * Makes the textures of {@code texture} statements ({@link TextureKind} lists the kinds and their
 * parameters). All 2D generators tile (they wrap at the edges, for the harness's REPEAT addressing)
 * and work in texel space with x along u and rows along v.
 *
 * <ul>
 *   <li>{@code bumps}: {@code count} raised-cosine bumps of random centre, radius (from {@code
 *       radius/3} to {@code radius}, in texture units) and height ({@code 0.5..1}), from {@code
 *       java.util.Random(seed)}, summed, scaled so the highest point is 1; the height is in every
 *       channel, alpha included.
 *   <li>{@code normals-from}: the tangent-space normal {@code normalize(-s dh/dx, -s dh/dy, 1)} of
 *       the source's red channel, with central differences per texel and {@code s = strength} (so
 *       the slope is per texel: a larger texture of the same bumps needs a larger strength), stored
 *       0.5-biased in RGB ({@code n * 0.5 + 0.5}), the source height in alpha. Green points along
 *       +v, the bitangent {@code w * cross(N, T)} of {@link Mesh}.
 *   <li>{@code checker}: {@code squares} x {@code squares} squares, colour {@code a} in the square
 *       at u = v = 0, alpha 1.
 *   <li>{@code sky}: a cube map of an outdoor environment in linear RGB: a sky from a pale horizon
 *       to a blue zenith, a sun (brighter than 1) toward {@code (0.5, 0.6, -0.6)}, and below the
 *       horizon a grey checkered ground plane one unit down, faded into the horizon.
 *   <li>{@code png}: a PNG (any format javax.imageio reads), stored bottom row first; with {@code
 *       srgb=1} (the default, for colour pictures) the colour channels are decoded from sRGB to
 *       linear, with {@code srgb=0} (normal and height maps) taken as they are.
 * </ul>
 */
public final class TextureGenerator {
  private static final double[] SUN = Vectors.normalize(new double[] {0.5, 0.6, -0.6});

  private TextureGenerator() {}

  /**
   * The texture of {@code spec}; {@code built} holds the textures made so far by name (the sources
   * of {@code normals-from}). Returns null after reporting an unreadable PNG.
   *
   * @param spec the texture statement
   * @param built the textures made so far, by name
   * @param directory the scene's folder, which a PNG path is relative to
   * @param diagnostics where an unreadable PNG is reported
   * @return the texture, or null
   */
  public static Texture make(
      Scene.TextureSpec spec, Map<String, Texture> built, Path directory, Diagnostics diagnostics) {
    return spec.kind().make(spec, built, directory, diagnostics);
  }

  /**
   * {@return a height field of raised-cosine bumps, the same for the same seed}
   *
   * @param size the side in texels
   * @param count how many bumps
   * @param seed the random seed
   * @param radius the largest bump's radius, as a fraction of the side
   */
  public static Texture bumps(int size, int count, long seed, double radius) {
    Random random = new Random(seed);
    double[] h = new double[size * size];
    for (int k = 0; k < count; k++) {
      double cx = random.nextDouble();
      double cy = random.nextDouble();
      double r = radius * (1.0 / 3 + 2.0 / 3 * random.nextDouble());
      double amplitude = 0.5 + 0.5 * random.nextDouble();
      int reach = (int) Math.ceil(r * size) + 1;
      int px = (int) Math.floor(cx * size);
      int py = (int) Math.floor(cy * size);
      for (int y = py - reach; y <= py + reach; y++) {
        for (int x = px - reach; x <= px + reach; x++) {
          double dx = (x + 0.5) / size - cx;
          double dy = (y + 0.5) / size - cy;
          double d = Math.sqrt(dx * dx + dy * dy);
          if (d >= r) continue;
          h[Math.floorMod(y, size) * size + Math.floorMod(x, size)] +=
              amplitude * (0.5 + 0.5 * Math.cos(Math.PI * d / r));
        }
      }
    }
    double max = 0;
    for (double v : h) max = Math.max(max, v);
    Texture t = Texture.blank(size, size, 1);
    for (int y = 0; y < size; y++) {
      for (int x = 0; x < size; x++) {
        double v = max > 0 ? h[y * size + x] / max : 0;
        t.set(0, x, y, v, v, v, v);
      }
    }
    return t;
  }

  /**
   * {@return the tangent-space normal map of a height field's red channel, by central differences}
   *
   * @param height the height field
   * @param strength the slope's scale
   */
  public static Texture normalsFrom(Texture height, double strength) {
    int w = height.width();
    int hgt = height.height();
    Texture t = Texture.blank(w, hgt, 1);
    for (int y = 0; y < hgt; y++) {
      for (int x = 0; x < w; x++) {
        double dx = (red(height, x + 1, y) - red(height, x - 1, y)) / 2;
        double dy = (red(height, x, y + 1) - red(height, x, y - 1)) / 2;
        double[] n = Vectors.normalize(new double[] {-strength * dx, -strength * dy, 1});
        t.set(0, x, y, n[0] * 0.5 + 0.5, n[1] * 0.5 + 0.5, n[2] * 0.5 + 0.5, red(height, x, y));
      }
    }
    return t;
  }

  private static double red(Texture t, int x, int y) {
    return t.texel(0, Math.floorMod(x, t.width()), Math.floorMod(y, t.height()))[0];
  }

  /**
   * {@return a checkerboard}
   *
   * @param size the side in texels
   * @param squares squares along each side
   * @param a the colour of the square at the origin, linear RGB
   * @param b the other colour, linear RGB
   */
  public static Texture checker(int size, int squares, double[] a, double[] b) {
    Texture t = Texture.blank(size, size, 1);
    for (int y = 0; y < size; y++) {
      for (int x = 0; x < size; x++) {
        boolean even = ((x * squares / size) + (y * squares / size)) % 2 == 0;
        double[] c = even ? a : b;
        t.set(0, x, y, c[0], c[1], c[2], 1);
      }
    }
    return t;
  }

  /**
   * {@return the sky cube map, each face {@code size} texels square}
   *
   * @param size the side of each face in texels
   */
  public static Texture sky(int size) {
    Texture t = Texture.blank(size, size, 6);
    for (int face = 0; face < 6; face++) {
      for (int y = 0; y < size; y++) {
        for (int x = 0; x < size; x++) {
          double[] d =
              Vectors.normalize(CubeFaces.direction(face, (x + 0.5) / size, (y + 0.5) / size));
          double[] c = skyColor(d);
          t.set(face, x, y, c[0], c[1], c[2], 1);
        }
      }
    }
    return t;
  }

  /**
   * The sky's linear RGB radiance in unit direction {@code d} (+Y up).
   *
   * @param d a unit direction
   * @return linear RGB
   */
  public static double[] skyColor(double[] d) {
    double[] horizon = {0.85, 0.88, 0.92};
    if (d[1] >= 0) {
      double[] zenith = {0.22, 0.42, 0.80};
      double k = Math.sqrt(d[1]);
      double sun = Math.max(Vectors.dot(d, SUN), 0);
      double disc = Math.pow(sun, 800) * 6 + Math.pow(sun, 12) * 0.35;
      return new double[] {
        mix(horizon[0], zenith[0], k) + disc,
        mix(horizon[1], zenith[1], k) + disc * 0.92,
        mix(horizon[2], zenith[2], k) + disc * 0.8
      };
    }
    double u = d[0] / -d[1];
    double v = d[2] / -d[1];
    boolean even =
        (Math.floorMod((long) Math.floor(u), 2) + Math.floorMod((long) Math.floor(v), 2)) % 2 == 0;
    double g = even ? 0.32 : 0.14;
    double fade = Math.min(1, -d[1] * 5);
    return new double[] {
      mix(horizon[0], g * 1.1, fade), mix(horizon[1], g, fade), mix(horizon[2], g * 0.85, fade)
    };
  }

  private static double mix(double a, double b, double k) {
    return a + (b - a) * k;
  }

  static Texture png(Scene.TextureSpec spec, Path directory, Diagnostics diagnostics) {
    Path file = directory.resolve(spec.argument());
    BufferedImage image;
    try {
      image = Files.isRegularFile(file) ? ImageIO.read(file.toFile()) : null;
      if (image == null && Files.isRegularFile(file)) {
        diagnostics.error(
            DiagnosticCode.SCENE_IMAGE_UNREADABLE,
            spec.position(),
            "'" + spec.argument() + "' is not an image javax.imageio can read");
        return null;
      }
    } catch (IOException | RuntimeException e) {
      diagnostics.error(
          DiagnosticCode.SCENE_IMAGE_UNREADABLE,
          spec.position(),
          "cannot read '" + spec.argument() + "': " + e.getMessage());
      return null;
    }
    if (image == null) {
      diagnostics.error(
          DiagnosticCode.SCENE_IMAGE_UNREADABLE,
          spec.position(),
          "no such file '" + spec.argument() + "' (resolved to " + file + ")");
      return null;
    }
    boolean srgb = spec.number("srgb") != 0;
    int w = image.getWidth();
    int h = image.getHeight();
    Texture t = Texture.blank(w, h, 1);
    for (int y = 0; y < h; y++) {
      for (int x = 0; x < w; x++) {
        int argb = image.getRGB(x, y);
        double r = ((argb >> 16) & 0xff) / 255.0;
        double g = ((argb >> 8) & 0xff) / 255.0;
        double b = (argb & 0xff) / 255.0;
        double a = ((argb >>> 24) & 0xff) / 255.0;
        if (srgb) {
          r = Srgb.decode(r);
          g = Srgb.decode(g);
          b = Srgb.decode(b);
        }
        t.set(0, x, h - 1 - y, r, g, b, a);
      }
    }
    return t;
  }
}
