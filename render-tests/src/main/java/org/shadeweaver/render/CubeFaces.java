package org.shadeweaver.render;

/**
 * Vulkan's cube-map face selection (Vulkan specification, "Cube Map Face Selection", the same table
 * as OpenGL's): the face is the major axis of the direction, and within it
 *
 * <pre>
 * face  index  sc   tc   ma
 *  +X     0    -z   -y   x
 *  -X     1    +z   -y   x
 *  +Y     2    +x   +z   y
 *  -Y     3    +x   -z   y
 *  +Z     4    +x   -y   z
 *  -Z     5    -x   -y   z
 * </pre>
 *
 * with {@code s = (sc / |ma| + 1) / 2} along a row and {@code t = (tc / |ma| + 1) / 2} down the
 * rows (row 0 at t = 0). So on the side faces +Y is up the picture (t = 0 is the top row) and on
 * the +Y face the top row looks toward -Z.
 */
public final class CubeFaces {
  private CubeFaces() {}

  /** The faces' names, in layer order. */
  public static final String[] NAMES = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

  /**
   * The face a direction looks up and its (s, t) there: {@code {face, s, t}}.
   *
   * @param x the direction's x
   * @param y the direction's y
   * @param z the direction's z
   * @return the face and its (s, t) in [0, 1]
   */
  public static double[] lookup(double x, double y, double z) {
    double ax = Math.abs(x);
    double ay = Math.abs(y);
    double az = Math.abs(z);
    int face;
    double sc;
    double tc;
    double ma;
    if (ax >= ay && ax >= az) {
      face = x >= 0 ? 0 : 1;
      sc = x >= 0 ? -z : z;
      tc = -y;
      ma = ax;
    } else if (ay >= az) {
      face = y >= 0 ? 2 : 3;
      sc = x;
      tc = y >= 0 ? z : -z;
      ma = ay;
    } else {
      face = z >= 0 ? 4 : 5;
      sc = z >= 0 ? x : -x;
      tc = -y;
      ma = az;
    }
    return new double[] {face, (sc / ma + 1) / 2, (tc / ma + 1) / 2};
  }

  /**
   * The (unnormalized) direction through face coordinates (s, t) of {@code face}.
   *
   * @param face a face's layer
   * @param s the face coordinate s, in [0, 1]
   * @param t the face coordinate t, in [0, 1]
   * @return the direction
   */
  public static double[] direction(int face, double s, double t) {
    double sc = 2 * s - 1;
    double tc = 2 * t - 1;
    return switch (face) {
      case 0 -> new double[] {1, -tc, -sc};
      case 1 -> new double[] {-1, -tc, sc};
      case 2 -> new double[] {sc, 1, tc};
      case 3 -> new double[] {sc, -1, -tc};
      case 4 -> new double[] {sc, -tc, 1};
      case 5 -> new double[] {-sc, -tc, -1};
      default -> throw new IllegalArgumentException("cube face " + face);
    };
  }
}
