package org.shadeweaver.render;

import java.util.Arrays;

/**
 * An immutable 4x4 matrix of doubles, column-major like GLSL ({@code get(row, col)}), acting on
 * column vectors: {@code a.times(b)} applies {@code b} first.
 */
public final class Mat4 {
  private final double[] m;

  private Mat4(double[] columnMajor) {
    this.m = columnMajor;
  }

  /**
   * From 16 values in column-major order.
   *
   * @param values 16 values, column by column
   * @return the matrix
   */
  public static Mat4 ofColumnMajor(double... values) {
    if (values.length != 16) throw new IllegalArgumentException("need 16 values");
    return new Mat4(values.clone());
  }

  /** {@return the identity matrix} */
  public static Mat4 identity() {
    return scaling(1, 1, 1);
  }

  /**
   * {@return the matrix that moves points by (x, y, z)}
   *
   * @param x the move along X
   * @param y the move along Y
   * @param z the move along Z
   */
  public static Mat4 translation(double x, double y, double z) {
    double[] a = identity().m.clone();
    a[12] = x;
    a[13] = y;
    a[14] = z;
    return new Mat4(a);
  }

  /**
   * {@return the matrix that scales each axis by its factor}
   *
   * @param x the factor along X
   * @param y the factor along Y
   * @param z the factor along Z
   */
  public static Mat4 scaling(double x, double y, double z) {
    double[] a = new double[16];
    a[0] = x;
    a[5] = y;
    a[10] = z;
    a[15] = 1;
    return new Mat4(a);
  }

  /**
   * {@return the rotation about the X axis, counter-clockwise looking down the axis}
   *
   * @param degrees the angle in degrees
   */
  public static Mat4 rotationX(double degrees) {
    double c = Math.cos(Math.toRadians(degrees));
    double s = Math.sin(Math.toRadians(degrees));
    return rows(1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0, 0, 0, 0, 1);
  }

  /**
   * {@return the rotation about the Y axis, counter-clockwise looking down the axis}
   *
   * @param degrees the angle in degrees
   */
  public static Mat4 rotationY(double degrees) {
    double c = Math.cos(Math.toRadians(degrees));
    double s = Math.sin(Math.toRadians(degrees));
    return rows(c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1);
  }

  /**
   * {@return the rotation about the Z axis, counter-clockwise looking down the axis}
   *
   * @param degrees the angle in degrees
   */
  public static Mat4 rotationZ(double degrees) {
    double c = Math.cos(Math.toRadians(degrees));
    double s = Math.sin(Math.toRadians(degrees));
    return rows(c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
  }

  /**
   * From 16 values written row by row, as matrices are printed.
   *
   * @param r 16 values, row by row
   * @return the matrix
   */
  public static Mat4 rows(double... r) {
    if (r.length != 16) throw new IllegalArgumentException("need 16 values");
    double[] a = new double[16];
    for (int row = 0; row < 4; row++) {
      for (int col = 0; col < 4; col++) a[col * 4 + row] = r[row * 4 + col];
    }
    return new Mat4(a);
  }

  /**
   * The right-handed view matrix (world to eye) of a camera at {@code eye} looking at {@code
   * target}: the eye looks down its -Z axis with +Y up, as in OpenGL's gluLookAt.
   *
   * @param eye the camera's position, world space
   * @param target the point it looks at
   * @param up the direction that is up in the image, roughly
   * @return the world-to-eye matrix
   */
  public static Mat4 lookAt(double[] eye, double[] target, double[] up) {
    double[] f = Vectors.normalize(Vectors.sub(target, eye));
    double[] s = Vectors.cross(f, up);
    if (Vectors.length(s) < 1e-9) s = Vectors.cross(f, Vectors.perpendicular(f));
    s = Vectors.normalize(s);
    double[] u = Vectors.cross(s, f);
    return rows(
        s[0],
        s[1],
        s[2],
        -Vectors.dot(s, eye),
        u[0],
        u[1],
        u[2],
        -Vectors.dot(u, eye),
        -f[0],
        -f[1],
        -f[2],
        Vectors.dot(f, eye),
        0,
        0,
        0,
        1);
  }

  /**
   * A perspective projection to Vulkan clip space: depth 0 at {@code near} and 1 at {@code far}.
   * With {@code flipY}, eye-space +Y goes to clip -Y, the top of a Vulkan framebuffer, so an image
   * rendered through a positive-height viewport is upright; without it +Y stays +Y (clip space with
   * y up, as used for the projector, whose texture coordinates have v up).
   *
   * @param fovYDegrees the vertical field of view in degrees
   * @param aspect width over height
   * @param near the distance of the near plane
   * @param far the distance of the far plane
   * @param flipY whether eye +Y goes to clip -Y (Vulkan's framebuffer top)
   * @return the projection
   */
  public static Mat4 perspective(
      double fovYDegrees, double aspect, double near, double far, boolean flipY) {
    double f = 1.0 / Math.tan(Math.toRadians(fovYDegrees) / 2);
    double y = flipY ? -f : f;
    return rows(
        f / aspect,
        0,
        0,
        0,
        0,
        y,
        0,
        0,
        0,
        0,
        far / (near - far),
        near * far / (near - far),
        0,
        0,
        -1,
        0);
  }

  /**
   * {@return the element at that row and column}
   *
   * @param row 0 to 3
   * @param col 0 to 3
   */
  public double get(int row, int col) {
    return m[col * 4 + row];
  }

  /**
   * This matrix applied after {@code b}.
   *
   * @param b the matrix applied first
   * @return the product
   */
  public Mat4 times(Mat4 b) {
    double[] r = new double[16];
    for (int col = 0; col < 4; col++) {
      for (int row = 0; row < 4; row++) {
        double s = 0;
        for (int k = 0; k < 4; k++) s += get(row, k) * b.get(k, col);
        r[col * 4 + row] = s;
      }
    }
    return new Mat4(r);
  }

  /**
   * Applies the matrix to the column vector (x, y, z, w).
   *
   * @param x the vector's x
   * @param y the vector's y
   * @param z the vector's z
   * @param w the vector's w: 1 for a point, 0 for a direction
   * @return the transformed vector, 4 values
   */
  public double[] transform(double x, double y, double z, double w) {
    double[] v = {x, y, z, w};
    double[] r = new double[4];
    for (int row = 0; row < 4; row++) {
      for (int k = 0; k < 4; k++) r[row] += get(row, k) * v[k];
    }
    return r;
  }

  /**
   * Transforms a point and divides by w.
   *
   * @param p a point, 3 values
   * @return the transformed point, 3 values
   */
  public double[] transformPoint(double[] p) {
    double[] r = transform(p[0], p[1], p[2], 1);
    return new double[] {r[0] / r[3], r[1] / r[3], r[2] / r[3]};
  }

  /** {@return the transpose} */
  public Mat4 transpose() {
    double[] r = new double[16];
    for (int row = 0; row < 4; row++) {
      for (int col = 0; col < 4; col++) r[row * 4 + col] = m[col * 4 + row];
    }
    return new Mat4(r);
  }

  /**
   * The inverse by cofactors; a singular matrix is a bug in the caller (IllegalStateException).
   *
   * @return the inverse
   */
  public Mat4 inverse() {
    double[] a = m;
    double[] inv = new double[16];
    inv[0] =
        a[5] * a[10] * a[15]
            - a[5] * a[11] * a[14]
            - a[9] * a[6] * a[15]
            + a[9] * a[7] * a[14]
            + a[13] * a[6] * a[11]
            - a[13] * a[7] * a[10];
    inv[4] =
        -a[4] * a[10] * a[15]
            + a[4] * a[11] * a[14]
            + a[8] * a[6] * a[15]
            - a[8] * a[7] * a[14]
            - a[12] * a[6] * a[11]
            + a[12] * a[7] * a[10];
    inv[8] =
        a[4] * a[9] * a[15]
            - a[4] * a[11] * a[13]
            - a[8] * a[5] * a[15]
            + a[8] * a[7] * a[13]
            + a[12] * a[5] * a[11]
            - a[12] * a[7] * a[9];
    inv[12] =
        -a[4] * a[9] * a[14]
            + a[4] * a[10] * a[13]
            + a[8] * a[5] * a[14]
            - a[8] * a[6] * a[13]
            - a[12] * a[5] * a[10]
            + a[12] * a[6] * a[9];
    inv[1] =
        -a[1] * a[10] * a[15]
            + a[1] * a[11] * a[14]
            + a[9] * a[2] * a[15]
            - a[9] * a[3] * a[14]
            - a[13] * a[2] * a[11]
            + a[13] * a[3] * a[10];
    inv[5] =
        a[0] * a[10] * a[15]
            - a[0] * a[11] * a[14]
            - a[8] * a[2] * a[15]
            + a[8] * a[3] * a[14]
            + a[12] * a[2] * a[11]
            - a[12] * a[3] * a[10];
    inv[9] =
        -a[0] * a[9] * a[15]
            + a[0] * a[11] * a[13]
            + a[8] * a[1] * a[15]
            - a[8] * a[3] * a[13]
            - a[12] * a[1] * a[11]
            + a[12] * a[3] * a[9];
    inv[13] =
        a[0] * a[9] * a[14]
            - a[0] * a[10] * a[13]
            - a[8] * a[1] * a[14]
            + a[8] * a[2] * a[13]
            + a[12] * a[1] * a[10]
            - a[12] * a[2] * a[9];
    inv[2] =
        a[1] * a[6] * a[15]
            - a[1] * a[7] * a[14]
            - a[5] * a[2] * a[15]
            + a[5] * a[3] * a[14]
            + a[13] * a[2] * a[7]
            - a[13] * a[3] * a[6];
    inv[6] =
        -a[0] * a[6] * a[15]
            + a[0] * a[7] * a[14]
            + a[4] * a[2] * a[15]
            - a[4] * a[3] * a[14]
            - a[12] * a[2] * a[7]
            + a[12] * a[3] * a[6];
    inv[10] =
        a[0] * a[5] * a[15]
            - a[0] * a[7] * a[13]
            - a[4] * a[1] * a[15]
            + a[4] * a[3] * a[13]
            + a[12] * a[1] * a[7]
            - a[12] * a[3] * a[5];
    inv[14] =
        -a[0] * a[5] * a[14]
            + a[0] * a[6] * a[13]
            + a[4] * a[1] * a[14]
            - a[4] * a[2] * a[13]
            - a[12] * a[1] * a[6]
            + a[12] * a[2] * a[5];
    inv[3] =
        -a[1] * a[6] * a[11]
            + a[1] * a[7] * a[10]
            + a[5] * a[2] * a[11]
            - a[5] * a[3] * a[10]
            - a[9] * a[2] * a[7]
            + a[9] * a[3] * a[6];
    inv[7] =
        a[0] * a[6] * a[11]
            - a[0] * a[7] * a[10]
            - a[4] * a[2] * a[11]
            + a[4] * a[3] * a[10]
            + a[8] * a[2] * a[7]
            - a[8] * a[3] * a[6];
    inv[11] =
        -a[0] * a[5] * a[11]
            + a[0] * a[7] * a[9]
            + a[4] * a[1] * a[11]
            - a[4] * a[3] * a[9]
            - a[8] * a[1] * a[7]
            + a[8] * a[3] * a[5];
    inv[15] =
        a[0] * a[5] * a[10]
            - a[0] * a[6] * a[9]
            - a[4] * a[1] * a[10]
            + a[4] * a[2] * a[9]
            + a[8] * a[1] * a[6]
            - a[8] * a[2] * a[5];
    double det = a[0] * inv[0] + a[1] * inv[4] + a[2] * inv[8] + a[3] * inv[12];
    if (Math.abs(det) < 1e-300 || !Double.isFinite(det)) {
      throw new IllegalStateException("singular matrix " + this);
    }
    for (int i = 0; i < 16; i++) inv[i] /= det;
    return new Mat4(inv);
  }

  /**
   * The normal matrix: the inverse transpose, which maps normals (covectors) like this maps points.
   *
   * @return the normal matrix
   */
  public Mat4 inverseTranspose() {
    return inverse().transpose();
  }

  /**
   * The upper-left 3x3 block, column-major (9 values).
   *
   * @return the 9 values
   */
  public double[] upper3x3() {
    return new double[] {m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]};
  }

  /**
   * The upper-left 3x3 block as a 4x4 matrix without translation or projection.
   *
   * @return the linear part
   */
  public Mat4 linearPart() {
    double[] a = new double[16];
    for (int col = 0; col < 3; col++) {
      for (int row = 0; row < 3; row++) a[col * 4 + row] = m[col * 4 + row];
    }
    a[15] = 1;
    return new Mat4(a);
  }

  /**
   * The 16 values, column-major, as std140 stores a mat4.
   *
   * @return a copy of the values
   */
  public double[] columnMajor() {
    return m.clone();
  }

  @Override
  public boolean equals(Object o) {
    return o instanceof Mat4 other && Arrays.equals(m, other.m);
  }

  @Override
  public int hashCode() {
    return Arrays.hashCode(m);
  }

  @Override
  public String toString() {
    StringBuilder out = new StringBuilder("[");
    for (int row = 0; row < 4; row++) {
      for (int col = 0; col < 4; col++) out.append(col == 0 ? "" : " ").append(get(row, col));
      out.append(row < 3 ? "; " : "]");
    }
    return out.toString();
  }
}
