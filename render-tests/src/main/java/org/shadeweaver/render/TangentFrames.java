package org.shadeweaver.render;

/**
 * Per-vertex tangents from texture-coordinate derivatives (Lengyel, "Computing Tangent Space Basis
 * Vectors for an Arbitrary Mesh", 2001).
 *
 * <p>Each triangle contributes {@code dP/du} and {@code dP/dv}, solved from its edges and their
 * texture-coordinate deltas, to its three vertices. At a vertex the summed {@code dP/du} is made
 * orthogonal to the normal (Gram-Schmidt) and normalized; {@code w} is the sign of {@code
 * dot(cross(N, T), dP/dv)}, so mirrored texture coordinates give the opposite sign. A triangle
 * whose texture coordinates have (almost) no area contributes nothing; a vertex left without a
 * usable tangent gets one perpendicular to its normal, with {@code w = 1}, so no component is ever
 * NaN.
 */
final class TangentFrames {
  private TangentFrames() {}

  /** Returns 4 values per vertex: the unit tangent and its handedness. */
  static double[] compute(double[] positions, double[] normals, double[] uvs, int[] indices) {
    int n = positions.length / 3;
    double[] su = new double[n * 3];
    double[] sv = new double[n * 3];
    for (int t = 0; t < indices.length; t += 3) {
      int i0 = indices[t];
      int i1 = indices[t + 1];
      int i2 = indices[t + 2];
      double[] p0 = at(positions, i0, 3);
      double[] e1 = Vectors.sub(at(positions, i1, 3), p0);
      double[] e2 = Vectors.sub(at(positions, i2, 3), p0);
      double du1 = uvs[i1 * 2] - uvs[i0 * 2];
      double dv1 = uvs[i1 * 2 + 1] - uvs[i0 * 2 + 1];
      double du2 = uvs[i2 * 2] - uvs[i0 * 2];
      double dv2 = uvs[i2 * 2 + 1] - uvs[i0 * 2 + 1];
      double det = du1 * dv2 - du2 * dv1;
      if (Math.abs(det) < 1e-14) continue;
      double r = 1 / det;
      double[] dPdu = Vectors.scale(Vectors.sub(Vectors.scale(e1, dv2), Vectors.scale(e2, dv1)), r);
      double[] dPdv = Vectors.scale(Vectors.sub(Vectors.scale(e2, du1), Vectors.scale(e1, du2)), r);
      if (!finite(dPdu) || !finite(dPdv)) continue;
      for (int i : new int[] {i0, i1, i2}) {
        for (int k = 0; k < 3; k++) {
          su[i * 3 + k] += dPdu[k];
          sv[i * 3 + k] += dPdv[k];
        }
      }
    }
    double[] out = new double[n * 4];
    for (int i = 0; i < n; i++) {
      double[] normal = at(normals, i, 3);
      double[] u = at(su, i, 3);
      double[] t = Vectors.sub(u, Vectors.scale(normal, Vectors.dot(normal, u)));
      double length = Vectors.length(t);
      double w = 1;
      if (length > 1e-10 * Math.max(1, Vectors.length(u)) && Double.isFinite(length)) {
        t = Vectors.scale(t, 1 / length);
        w = Vectors.dot(Vectors.cross(normal, t), at(sv, i, 3)) < 0 ? -1 : 1;
      } else {
        t = Vectors.perpendicular(normal);
      }
      System.arraycopy(t, 0, out, i * 4, 3);
      out[i * 4 + 3] = w;
    }
    return out;
  }

  private static double[] at(double[] a, int i, int n) {
    double[] out = new double[n];
    System.arraycopy(a, i * n, out, 0, n);
    return out;
  }

  private static boolean finite(double[] v) {
    return Double.isFinite(v[0]) && Double.isFinite(v[1]) && Double.isFinite(v[2]);
  }
}
