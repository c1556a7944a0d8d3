package org.shadeweaver.rendertests.hardcases;

import java.util.Random;

/** Double-precision vector helpers for the references, and float helpers for making inputs. */
final class D {
  private D() {}

  /** The xyz of vec4 number {@code k} (0-3) of a pixel's inputs, in double. */
  static double[] v3(float[] in, int k) {
    return new double[] {in[k * 4], in[k * 4 + 1], in[k * 4 + 2]};
  }

  /** Vulkan lets a device flush denormals; lavapipe does. A component below FLT_MIN reads as 0. */
  static double[] ftz(double[] v) {
    double[] o = v.clone();
    for (int i = 0; i < o.length; i++) if (Math.abs(o[i]) < Float.MIN_NORMAL) o[i] = 0;
    return o;
  }

  static double dot(double[] a, double[] b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }

  static double length(double[] a) {
    return Math.sqrt(dot(a, a));
  }

  static double[] add(double[] a, double[] b) {
    return new double[] {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
  }

  static double[] sub(double[] a, double[] b) {
    return new double[] {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  }

  static double[] scale(double[] a, double s) {
    return new double[] {a[0] * s, a[1] * s, a[2] * s};
  }

  static double[] neg(double[] a) {
    return scale(a, -1);
  }

  static double[] cross(double[] a, double[] b) {
    return new double[] {
      a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]
    };
  }

  /** The library's normalize: unit length, and the zero vector stays zero. */
  static double[] normalize(double[] a) {
    double[] f = ftz(a);
    double l = length(f);
    return l > 0 ? scale(f, 1 / l) : new double[3];
  }

  static double[] reflect(double[] i, double[] n) {
    return sub(i, scale(n, 2 * dot(n, i)));
  }

  static double clamp(double x, double lo, double hi) {
    return Math.max(lo, Math.min(hi, x));
  }

  /** GLSL pow for a base >= 0, with pow(0, 0) = 1 (Java's convention). */
  static double pow(double base, double exponent) {
    return Math.pow(base, exponent);
  }

  static double[] of(double... xyz) {
    return xyz;
  }

  static double[] rgb(double s) {
    return new double[] {s, s, s, 0};
  }

  /** A uniformly random unit vector (double). */
  static double[] randomUnit(Random r) {
    while (true) {
      double[] v = {r.nextDouble() * 2 - 1, r.nextDouble() * 2 - 1, r.nextDouble() * 2 - 1};
      double l = length(v);
      if (l > 0.1 && l <= 1) return scale(v, 1 / l);
    }
  }

  /** A unit vector perpendicular to unit {@code n}. */
  static double[] perpendicular(double[] n, Random r) {
    double[] a = randomUnit(r);
    double[] p = sub(a, scale(n, dot(a, n)));
    double l = length(p);
    return l > 1e-3 ? scale(p, 1 / l) : perpendicular(n, r);
  }

  /** Rotates unit {@code d} by {@code angle} toward unit {@code p}, perpendicular to it. */
  static double[] tilt(double[] d, double[] p, double angle) {
    return add(scale(d, Math.cos(angle)), scale(p, Math.sin(angle)));
  }

  /** Rounds to float and writes into {@code out} at vec4 {@code k}. */
  static void put(float[] out, int k, double... values) {
    for (int i = 0; i < values.length; i++) out[k * 4 + i] = (float) values[i];
  }
}
