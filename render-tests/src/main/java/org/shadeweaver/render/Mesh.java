package org.shadeweaver.render;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * An indexed triangle mesh in the harness's vertex layout ({@link HarnessInterface.Attribute}): per
 * vertex 12 floats, position (3), unit normal (3), unit tangent (3) with handedness {@code w} (1),
 * texture coordinate (2).
 *
 * <p>Conventions: triangles are counter-clockwise seen from the side the normals point to (the
 * outside); texture coordinates have v up the picture (OpenGL's, so {@code v = 0} is the bottom row
 * of a picture, see {@link Texture}); the tangent is {@code dP/du} made orthogonal to the normal,
 * and {@code w} is the sign with {@code dP/dv ~ w * cross(normal, tangent)} (MikkTSpace's
 * bitangent): +1 for the layouts made here, -1 where the texture is mirrored.
 *
 * @param vertices the interleaved vertex floats, {@link #STRIDE} a vertex, in {@link
 *     HarnessInterface.Attribute} order
 * @param indices three vertex indices a triangle
 */
public record Mesh(float[] vertices, int[] indices) {
  /** Floats per vertex. */
  public static final int STRIDE = HarnessInterface.VERTEX_FLOATS;

  /**
   * Checks the array sizes and copies them.
   *
   * @param vertices the interleaved vertex floats, {@link #STRIDE} a vertex, in {@link
   *     HarnessInterface.Attribute} order
   * @param indices three vertex indices a triangle
   */
  public Mesh {
    if (vertices.length % STRIDE != 0 || indices.length % 3 != 0) {
      throw new IllegalArgumentException("bad mesh array sizes");
    }
    vertices = vertices.clone();
    indices = indices.clone();
  }

  /** {@return the number of vertices} */
  public int vertexCount() {
    return vertices.length / STRIDE;
  }

  /** {@return the number of triangles} */
  public int triangleCount() {
    return indices.length / 3;
  }

  /**
   * {@return the object-space position of vertex {@code i}}
   *
   * @param i a vertex index
   */
  public double[] position(int i) {
    return attribute(i, HarnessInterface.Attribute.POSITION);
  }

  /**
   * {@return the unit normal of vertex {@code i}}
   *
   * @param i a vertex index
   */
  public double[] normal(int i) {
    return attribute(i, HarnessInterface.Attribute.NORMAL);
  }

  /**
   * The tangent with handedness in the fourth component.
   *
   * @param i a vertex index
   * @return 4 values
   */
  public double[] tangent(int i) {
    return attribute(i, HarnessInterface.Attribute.TANGENT);
  }

  /**
   * {@return the texture coordinate of vertex {@code i}}
   *
   * @param i a vertex index
   */
  public double[] texcoord(int i) {
    return attribute(i, HarnessInterface.Attribute.TEXCOORD);
  }

  /**
   * Vertex {@code vertex}'s value of {@code a}.
   *
   * @param vertex a vertex index
   * @param a the attribute
   * @return its components
   */
  public double[] attribute(int vertex, HarnessInterface.Attribute a) {
    double[] out = new double[a.components()];
    int from = vertex * STRIDE + a.offset();
    for (int k = 0; k < out.length; k++) out[k] = vertices[from + k];
    return out;
  }

  /**
   * The mesh file's bytes ({@link HarnessInterface#MESH}): magic, vertex count, index count,
   * vertices, indices, little endian.
   *
   * @return the bytes
   */
  public byte[] toBytes() {
    ByteBuffer b =
        HarnessInterface.MESH.start(
            vertices.length * HarnessInterface.FLOAT_BYTES
                + indices.length * HarnessInterface.INDEX_BYTES,
            vertexCount(),
            indices.length);
    for (float f : vertices) b.putFloat(f);
    for (int i : indices) b.putInt(i);
    return b.array();
  }

  /**
   * Writes the mesh file the harness reads.
   *
   * @param file where to write it
   * @throws IOException when it cannot be written
   */
  public void write(Path file) throws IOException {
    Files.write(file, toBytes());
  }
}
