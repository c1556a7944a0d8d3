package org.shadeweaver.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.HashSet;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;

class MeshTest {
  private static final Map<String, Mesh> MESHES =
      Map.of(
          "sphere", MeshBuilder.sphere(1, 24, 12),
          "torus", MeshBuilder.torus(1, 0.35, 24, 12),
          "plane", MeshBuilder.plane(2, 3),
          "cube", MeshBuilder.cube(1.5),
          "teapot", Teapot.mesh(6, 1));

  @Test
  void everyMeshHasAUnitOrthogonalFrameAndNoNaN() {
    MESHES.forEach(
        (name, m) -> {
          for (float f : m.vertices())
            assertTrue(Float.isFinite(f), name + " has a non-finite float");
          for (int i = 0; i < m.vertexCount(); i++) {
            double[] n = m.normal(i);
            double[] t = m.tangent(i);
            double[] t3 = {t[0], t[1], t[2]};
            assertEquals(1, Vectors.length(n), 1e-5, name + " normal " + i);
            assertEquals(1, Vectors.length(t3), 1e-5, name + " tangent " + i);
            assertEquals(0, Vectors.dot(n, t3), 1e-5, name + " tangent not orthogonal at " + i);
            assertEquals(1, Math.abs(t[3]), 0, name + " handedness " + i);
          }
          for (int idx : m.indices()) assertTrue(idx >= 0 && idx < m.vertexCount());
        });
  }

  @Test
  void layoutsHaveRightHandedFrames() {
    for (String name : new String[] {"sphere", "torus", "plane", "cube", "teapot"}) {
      Mesh m = MESHES.get(name);
      for (int i = 0; i < m.vertexCount(); i++) {
        assertEquals(1, m.tangent(i)[3], name + " vertex " + i + " is mirrored");
      }
    }
  }

  @Test
  void mirroredTextureCoordinatesFlipTheHandedness() {
    Mesh plane = MeshBuilder.plane(2, 1);
    MeshBuilder b = new MeshBuilder();
    for (int i = 0; i < plane.vertexCount(); i++) {
      double[] uv = plane.texcoord(i);
      b.vertex(plane.position(i), plane.normal(i), 1 - uv[0], uv[1]);
    }
    for (int t = 0; t < plane.indices().length; t += 3) {
      b.triangle(plane.indices()[t], plane.indices()[t + 1], plane.indices()[t + 2]);
    }
    Mesh mirrored = b.build();
    for (int i = 0; i < mirrored.vertexCount(); i++) {
      assertEquals(-1, mirrored.tangent(i)[3]);
      assertEquals(-1, mirrored.tangent(i)[0], 1e-6);
    }
  }

  @Test
  void degenerateTextureCoordinatesGetAPerpendicularFallback() {
    MeshBuilder b = new MeshBuilder();
    double[] n = Vectors.normalize(new double[] {0, 1, 1});
    b.vertex(new double[] {0, 0, 0}, n, 0.5, 0.5);
    b.vertex(new double[] {1, 0, 0}, n, 0.5, 0.5);
    b.vertex(new double[] {0, 1, -1}, n, 0.5, 0.5);
    b.triangle(0, 1, 2);
    Mesh m = b.build();
    for (int i = 0; i < 3; i++) {
      double[] t = m.tangent(i);
      assertEquals(0, Vectors.dot(n, new double[] {t[0], t[1], t[2]}), 1e-6);
      assertEquals(1, Vectors.length(new double[] {t[0], t[1], t[2]}), 1e-6);
      assertEquals(1, t[3]);
    }
  }

  @Test
  void trianglesAreCounterClockwiseAroundTheNormals() {
    MESHES.forEach(
        (name, m) -> {
          int[] ix = m.indices();
          for (int t = 0; t < ix.length; t += 3) {
            double[] a = m.position(ix[t]);
            double[] face =
                Vectors.cross(
                    Vectors.sub(m.position(ix[t + 1]), a), Vectors.sub(m.position(ix[t + 2]), a));
            double[] normals =
                Vectors.add(Vectors.add(m.normal(ix[t]), m.normal(ix[t + 1])), m.normal(ix[t + 2]));
            assertTrue(
                Vectors.dot(face, normals) > 0, name + " triangle " + t / 3 + " is clockwise");
          }
        });
  }

  @Test
  void closedMeshesPointOutward() {
    for (String name : new String[] {"sphere", "torus", "cube"}) {
      Mesh m = MESHES.get(name);
      double volume = signedVolume(m);
      assertTrue(volume > 0, name + " encloses a negative volume");
      for (int i = 0; i < m.vertexCount(); i++) {
        double[] p = m.position(i);
        double[] out = name.equals("torus") ? torusOutward(p) : p;
        assertTrue(Vectors.dot(m.normal(i), out) > 0, name + " normal " + i + " points inward");
      }
    }
    assertEquals(4.0 / 3 * Math.PI, signedVolume(MeshBuilder.sphere(1, 96, 48)), 0.01);
    assertEquals(1.5 * 1.5 * 1.5, signedVolume(MESHES.get("cube")), 1e-5);
  }

  private static double[] torusOutward(double[] p) {
    double r = Math.hypot(p[0], p[2]);
    return new double[] {p[0] - p[0] / r, p[1], p[2] - p[2] / r};
  }

  /**
   * The divergence-theorem volume: positive when every triangle winds counter-clockwise outside.
   */
  static double signedVolume(Mesh m) {
    double v = 0;
    int[] ix = m.indices();
    for (int t = 0; t < ix.length; t += 3) {
      v +=
          Vectors.dot(
                  m.position(ix[t]), Vectors.cross(m.position(ix[t + 1]), m.position(ix[t + 2])))
              / 6;
    }
    return v;
  }

  @Test
  void teapotHas32PatchesAndTheKnownBoundingBox() {
    assertEquals(32, Teapot.PATCHES.length);
    assertEquals(306, Teapot.POINTS.length);
    Set<Integer> usedPoints = new HashSet<>();
    for (int[] patch : Teapot.PATCHES) {
      assertEquals(16, patch.length);
      for (int i : patch) {
        assertTrue(i >= 1 && i <= 306);
        usedPoints.add(i);
      }
    }
    assertEquals(306 - 4, usedPoints.size(), "only the lid's four near-pole points are unused");
    int n = 6;
    Mesh m = MESHES.get("teapot");
    assertEquals(32 * (n + 1) * (n + 1), m.vertexCount());
    double[] min = {1e9, 1e9, 1e9};
    double[] max = {-1e9, -1e9, -1e9};
    for (int i = 0; i < m.vertexCount(); i++) {
      double[] p = m.position(i);
      for (int k = 0; k < 3; k++) {
        min[k] = Math.min(min[k], p[k]);
        max[k] = Math.max(max[k], p[k]);
      }
    }
    assertEquals(0, min[1], 1e-6);
    assertEquals(3.15, max[1], 1e-6);
    assertEquals(-2, min[2], 1e-6);
    assertEquals(2, max[2], 1e-6);
    assertEquals(-3, min[0], 1e-6, "the handle's outer corner point");
    assertTrue(max[0] > 3.2 && max[0] < 3.525, "spout reaches x = " + max[0]);
    Mesh big = Teapot.mesh(2, 0.5);
    assertEquals(3.15 * 0.5, maxY(big), 1e-6);
  }

  private static double maxY(Mesh m) {
    double y = -1e9;
    for (int i = 0; i < m.vertexCount(); i++) y = Math.max(y, m.position(i)[1]);
    return y;
  }

  @Test
  void teapotPoleNormalsFollowTheAxis() {
    Mesh m = MESHES.get("teapot");
    boolean sawTop = false;
    boolean sawBottom = false;
    for (int i = 0; i < m.vertexCount(); i++) {
      double[] p = m.position(i);
      if (Math.hypot(p[0], p[2]) > 1e-6) continue;
      if (Math.abs(p[1] - 3.15) < 1e-5) {
        sawTop = true;
        assertTrue(m.normal(i)[1] > 0.99, "lid pole normal " + m.normal(i)[1]);
      }
      if (Math.abs(p[1]) < 1e-5) {
        sawBottom = true;
        assertTrue(m.normal(i)[1] < -0.99, "bottom pole normal " + m.normal(i)[1]);
      }
    }
    assertTrue(sawTop && sawBottom);
  }

  @Test
  void wvmeshLayout() {
    Mesh m = MeshBuilder.cube(1);
    ByteBuffer b = ByteBuffer.wrap(m.toBytes()).order(ByteOrder.LITTLE_ENDIAN);
    assertEquals(
        "WVMESH1\0", new String(m.toBytes(), 0, 8, java.nio.charset.StandardCharsets.US_ASCII));
    assertEquals(24, b.getInt(8));
    assertEquals(36, b.getInt(12));
    assertEquals(16 + 24 * 48 + 36 * 4, m.toBytes().length);
    assertEquals(m.vertices()[0], b.getFloat(16));
    assertEquals(m.vertices()[11], b.getFloat(16 + 44));
    assertEquals(m.indices()[1], b.getInt(16 + 24 * 48 + 4));
  }
}
