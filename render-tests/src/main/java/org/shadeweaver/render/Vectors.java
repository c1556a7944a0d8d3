package org.shadeweaver.render;

/** Small 3-vector operations on {@code double[3]}, for mesh and matrix construction. */
final class Vectors {
  private Vectors() {}

  static double[] sub(double[] a, double[] b) {
    return new double[] {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  }

  static double[] add(double[] a, double[] b) {
    return new double[] {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
  }

  static double[] scale(double[] a, double s) {
    return new double[] {a[0] * s, a[1] * s, a[2] * s};
  }

  static double dot(double[] a, double[] b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }

  static double[] cross(double[] a, double[] b) {
    return new double[] {
      a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]
    };
  }

  static double length(double[] a) {
    return Math.sqrt(dot(a, a));
  }

  /** The unit vector along {@code a}; {@code a} must not be zero. */
  static double[] normalize(double[] a) {
    double l = length(a);
    if (!(l > 0) || !Double.isFinite(l)) throw new IllegalStateException("zero vector");
    return scale(a, 1 / l);
  }

  /** A unit vector perpendicular to the unit vector {@code n}, from the axis least along it. */
  static double[] perpendicular(double[] n) {
    double ax = Math.abs(n[0]);
    double ay = Math.abs(n[1]);
    double az = Math.abs(n[2]);
    double[] axis =
        ax <= ay && ax <= az
            ? new double[] {1, 0, 0}
            : ay <= az ? new double[] {0, 1, 0} : new double[] {0, 0, 1};
    return normalize(sub(axis, scale(n, dot(n, axis))));
  }
}
