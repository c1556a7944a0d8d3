package org.shadeweaver.render;

import java.util.Arrays;

/**
 * Builds the scene meshes ({@link MeshKind} lists them): sphere, torus, plane, cube and (with
 * {@link Teapot}) the Utah teapot. Vertices get positions, normals and texture coordinates; {@link
 * #build} derives the tangent frames from the texture coordinates.
 */
public final class MeshBuilder {
  private double[] data = new double[8 * 64];
  private int vertexCount;
  private int[] indices = new int[64];
  private int indexCount;

  /**
   * The mesh a scene's {@code mesh} statement asks for (built as its {@link MeshKind} says).
   *
   * @param spec the scene's mesh statement
   * @return the mesh
   */
  public static Mesh of(Scene.MeshSpec spec) {
    return spec.kind().build(spec);
  }

  /**
   * A UV sphere about the origin: u = longitude (0 at +Z, increasing toward +X), v = latitude from
   * the south pole (0) to the north pole (1). The seam column is duplicated; the zero-area
   * triangles at the poles are left out.
   *
   * @param radius the sphere's radius
   * @param segments the columns around the axis
   * @param rings the rows from pole to pole
   * @return the mesh
   */
  public static Mesh sphere(double radius, int segments, int rings) {
    MeshBuilder b = new MeshBuilder();
    for (int j = 0; j <= rings; j++) {
      double v = (double) j / rings;
      double theta = Math.PI * (1 - v);
      for (int i = 0; i <= segments; i++) {
        double u = (double) i / segments;
        double phi = 2 * Math.PI * u;
        double[] n = {
          Math.sin(theta) * Math.sin(phi), Math.cos(theta), Math.sin(theta) * Math.cos(phi)
        };
        if (j == 0 || j == rings) n = new double[] {0, j == 0 ? -1 : 1, 0};
        b.vertex(Vectors.scale(n, radius), n, u, v);
      }
    }
    for (int j = 0; j < rings; j++) {
      for (int i = 0; i < segments; i++) {
        int a = j * (segments + 1) + i;
        int c = a + segments + 2;
        if (j > 0) b.triangle(a, a + 1, c);
        if (j < rings - 1) b.triangle(a, c, c - 1);
      }
    }
    return b.build();
  }

  /**
   * A torus about the Y axis: u around the axis (0 at +Z, toward +X), v around the tube (0 at the
   * outer equator, then up over the top).
   *
   * @param major the distance from the axis to the tube's centre
   * @param minor the tube's radius
   * @param segments the columns around the axis
   * @param rings the rows around the tube
   * @return the mesh
   */
  public static Mesh torus(double major, double minor, int segments, int rings) {
    MeshBuilder b = new MeshBuilder();
    for (int j = 0; j <= rings; j++) {
      double v = (double) j / rings;
      double psi = 2 * Math.PI * v;
      for (int i = 0; i <= segments; i++) {
        double u = (double) i / segments;
        double phi = 2 * Math.PI * u;
        double[] n = {Math.cos(psi) * Math.sin(phi), Math.sin(psi), Math.cos(psi) * Math.cos(phi)};
        double ring = major + minor * Math.cos(psi);
        double[] p = {ring * Math.sin(phi), minor * Math.sin(psi), ring * Math.cos(phi)};
        b.vertex(p, n, u, v);
      }
    }
    b.grid(segments, rings, 0);
    return b.build();
  }

  /**
   * A square in the XZ plane facing +Y: u along +X, v along -Z (away from a camera at +Z).
   *
   * @param size the side's length
   * @param segments the squares along each side
   * @return the mesh
   */
  public static Mesh plane(double size, int segments) {
    MeshBuilder b = new MeshBuilder();
    b.face(
        new double[] {0, 1, 0}, new double[] {1, 0, 0}, new double[] {0, 0, -1}, size, segments, 0);
    return b.build();
  }

  /**
   * An axis-aligned cube about the origin, four vertices a face, each face's picture upright.
   *
   * @param size the side's length
   * @return the mesh
   */
  public static Mesh cube(double size) {
    MeshBuilder b = new MeshBuilder();
    double[][] normals = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (double[] n : normals) {
      double[] up =
          n[1] > 0
              ? new double[] {0, 0, -1}
              : n[1] < 0 ? new double[] {0, 0, 1} : new double[] {0, 1, 0};
      b.face(n, Vectors.cross(up, n), up, size, 1, size / 2);
    }
    return b.build();
  }

  /** A square of side {@code size} centred at {@code n * offset}, u along {@code du}. */
  private void face(
      double[] n, double[] du, double[] dv, double size, int segments, double offset) {
    int first = vertexCount;
    for (int j = 0; j <= segments; j++) {
      double v = (double) j / segments;
      for (int i = 0; i <= segments; i++) {
        double u = (double) i / segments;
        double[] p =
            Vectors.add(
                Vectors.scale(n, offset),
                Vectors.add(
                    Vectors.scale(du, (u - 0.5) * size), Vectors.scale(dv, (v - 0.5) * size)));
        vertex(p, n, u, v);
      }
    }
    grid(segments, segments, first);
  }

  /** Two counter-clockwise triangles per cell of a (columns+1) x (rows+1) vertex grid. */
  void grid(int columns, int rows, int first) {
    for (int j = 0; j < rows; j++) {
      for (int i = 0; i < columns; i++) {
        int a = first + j * (columns + 1) + i;
        int c = a + columns + 2;
        triangle(a, a + 1, c);
        triangle(a, c, c - 1);
      }
    }
  }

  int vertex(double[] p, double[] n, double u, double v) {
    if (data.length < (vertexCount + 1) * 8) data = Arrays.copyOf(data, data.length * 2);
    int o = vertexCount * 8;
    System.arraycopy(p, 0, data, o, 3);
    System.arraycopy(n, 0, data, o + 3, 3);
    data[o + 6] = u;
    data[o + 7] = v;
    return vertexCount++;
  }

  void triangle(int a, int b, int c) {
    if (indices.length < indexCount + 3) indices = Arrays.copyOf(indices, indices.length * 2);
    indices[indexCount++] = a;
    indices[indexCount++] = b;
    indices[indexCount++] = c;
  }

  int vertexCount() {
    return vertexCount;
  }

  /**
   * The mesh without zero-area triangles and with each triangle wound counter-clockwise around its
   * vertices' normals, for surfaces whose parameterization does not fix the winding.
   */
  Mesh buildOriented() {
    int kept = 0;
    for (int t = 0; t < indexCount; t += 3) {
      int a = indices[t];
      int b = indices[t + 1];
      int c = indices[t + 2];
      double[] pa = point(a);
      double[] face = Vectors.cross(Vectors.sub(point(b), pa), Vectors.sub(point(c), pa));
      double scale =
          Math.max(
              Vectors.dot(Vectors.sub(point(b), pa), Vectors.sub(point(b), pa)),
              Vectors.dot(Vectors.sub(point(c), pa), Vectors.sub(point(c), pa)));
      if (Vectors.length(face) <= 1e-12 * scale || scale == 0) continue;
      double[] n = Vectors.add(Vectors.add(normalOf(a), normalOf(b)), normalOf(c));
      boolean flip = Vectors.dot(face, n) < 0;
      indices[kept++] = a;
      indices[kept++] = flip ? c : b;
      indices[kept++] = flip ? b : c;
    }
    indexCount = kept;
    return build();
  }

  private double[] point(int i) {
    return new double[] {data[i * 8], data[i * 8 + 1], data[i * 8 + 2]};
  }

  private double[] normalOf(int i) {
    return new double[] {data[i * 8 + 3], data[i * 8 + 4], data[i * 8 + 5]};
  }

  /** The mesh, with tangent frames from {@link TangentFrames}. */
  Mesh build() {
    double[] positions = new double[vertexCount * 3];
    double[] normals = new double[vertexCount * 3];
    double[] uvs = new double[vertexCount * 2];
    for (int i = 0; i < vertexCount; i++) {
      double[] n =
          Vectors.normalize(new double[] {data[i * 8 + 3], data[i * 8 + 4], data[i * 8 + 5]});
      for (int k = 0; k < 3; k++) {
        positions[i * 3 + k] = data[i * 8 + k];
        normals[i * 3 + k] = n[k];
      }
      uvs[i * 2] = data[i * 8 + 6];
      uvs[i * 2 + 1] = data[i * 8 + 7];
    }
    int[] tri = Arrays.copyOf(indices, indexCount);
    double[] tangents = TangentFrames.compute(positions, normals, uvs, tri);
    float[] v = new float[vertexCount * Mesh.STRIDE];
    put(v, HarnessInterface.Attribute.POSITION, positions);
    put(v, HarnessInterface.Attribute.NORMAL, normals);
    put(v, HarnessInterface.Attribute.TANGENT, tangents);
    put(v, HarnessInterface.Attribute.TEXCOORD, uvs);
    return new Mesh(v, tri);
  }

  /**
   * Writes {@code values} ({@code a.components()} a vertex) into the vertices' slots of {@code a}.
   */
  private static void put(float[] vertices, HarnessInterface.Attribute a, double[] values) {
    int n = a.components();
    int offset = a.offset();
    for (int i = 0; i < values.length / n; i++) {
      for (int k = 0; k < n; k++)
        vertices[i * Mesh.STRIDE + offset + k] = (float) values[i * n + k];
    }
  }
}
