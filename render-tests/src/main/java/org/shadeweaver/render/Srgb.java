package org.shadeweaver.render;

/**
 * The sRGB transfer function (IEC 61966-2-1): encoding {@code 12.92 c} for {@code c <= 0.0031308},
 * else {@code 1.055 c^(1/2.4) - 0.055}; decoding its inverse ({@code c / 12.92} for {@code c <=
 * 0.04045}, else {@code ((c + 0.055) / 1.055)^2.4}).
 */
public final class Srgb {
  private Srgb() {}

  /**
   * Linear [0, 1] to sRGB-encoded [0, 1]; values outside [0, 1] (and NaN, to 0) are clamped.
   *
   * @param linear a linear value
   * @return the encoded value
   */
  public static double encode(double linear) {
    double c = Double.isNaN(linear) ? 0 : Math.min(1, Math.max(0, linear));
    return c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055;
  }

  /**
   * sRGB-encoded [0, 1] to linear.
   *
   * @param encoded an sRGB-encoded value, clamped to [0, 1]
   * @return the linear value
   */
  public static double decode(double encoded) {
    double c = Math.min(1, Math.max(0, encoded));
    return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
  }

  /**
   * The 8-bit sRGB code of a linear value, rounded to nearest.
   *
   * @param linear a linear value
   * @return the code, 0 to 255
   */
  public static int encode8(double linear) {
    return (int) Math.round(encode(linear) * 255);
  }
}
