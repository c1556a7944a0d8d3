package org.shadeweaver.render;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * An indexed triangle mesh in the harness's vertex layout: per vertex 12 floats, position (3),
 * unit normal (3), unit tangent (3) with handedness {@code w} (1), texture coordinate (2).
 *
 * <p>Conventions: triangles are counter-clockwise seen from the side the normals point to (the
 * outside); texture coordinates have v up the picture (OpenGL's, so {@code v = 0} is the bottom
 * row of a picture, see {@link Texture}); the tangent is {@code dP/du} made orthogonal to the
 * normal, and {@code w} is the sign with {@code dP/dv ~ w * cross(normal, tangent)} (MikkTSpace's
 * bitangent): +1 for the layouts made here, -1 where the texture is mirrored.
 */
public record Mesh(float[] vertices, int[] indices) {
  /** Floats per vertex. */
  public static final int STRIDE = 12;

  public Mesh {
    if (vertices.length % STRIDE != 0 || indices.length % 3 != 0) {
      throw new IllegalArgumentException("bad mesh array sizes");
    }
    vertices = vertices.clone();
    indices = indices.clone();
  }

  public int vertexCount() {
    return vertices.length / STRIDE;
  }

  public int triangleCount() {
    return indices.length / 3;
  }

  public double[] position(int i) {
    return slice(i, 0, 3);
  }

  public double[] normal(int i) {
    return slice(i, 3, 3);
  }

  /** The tangent with handedness in the fourth component. */
  public double[] tangent(int i) {
    return slice(i, 6, 4);
  }

  public double[] texcoord(int i) {
    return slice(i, 10, 2);
  }

  private double[] slice(int vertex, int from, int n) {
    double[] out = new double[n];
    for (int k = 0; k < n; k++) out[k] = vertices[vertex * STRIDE + from + k];
    return out;
  }

  /** The WVMESH1 bytes: magic, vertex count, index count, vertices, indices, little endian. */
  public byte[] toBytes() {
    ByteBuffer b = ByteBuffer.allocate(16 + vertices.length * 4 + indices.length * 4)
        .order(ByteOrder.LITTLE_ENDIAN);
    b.put("WVMESH1\0".getBytes(java.nio.charset.StandardCharsets.US_ASCII));
    b.putInt(vertexCount()).putInt(indices.length);
    for (float f : vertices) b.putFloat(f);
    for (int i : indices) b.putInt(i);
    return b.array();
  }

  public void write(Path file) throws IOException {
    Files.write(file, toBytes());
  }
}
