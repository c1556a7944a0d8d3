package org.shadeweaver.render;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;

/**
 * std140 storage of GLSL uniform types (OpenGL 4.5 specification, section 7.6.2.2): scalars 4
 * bytes aligned to 4; {@code vec2} 8 aligned to 8; {@code vec3} 12 aligned to 16; {@code vec4}
 * 16; a {@code matCxR} is C column vectors, each stored as a {@code vec4} (stride 16), aligned to
 * 16: {@code mat3} 48 bytes, {@code mat4} 64. Column-major, little endian (what SPIR-V's
 * {@code ColMajor}, {@code MatrixStride 16} decorations say). {@code int}/{@code uint} are stored
 * as 32-bit integers, {@code bool} as 0 or 1.
 */
public final class Std140 {
  private Std140() {}

  /** The shape of a GLSL type: scalar kind, columns (1 for non-matrices) and rows. */
  public record Shape(char scalar, int columns, int rows) {
    public int components() {
      return columns * rows;
    }

    public int size() {
      return columns > 1 ? 16 * columns : 4 * rows;
    }

    public int alignment() {
      return columns > 1 || rows >= 3 ? 16 : 4 * rows;
    }
  }

  /** The shape of {@code glslType}, or null for types a uniform block here cannot hold. */
  public static Shape shape(String glslType) {
    switch (glslType) {
      case "float":
        return new Shape('f', 1, 1);
      case "int":
        return new Shape('i', 1, 1);
      case "uint":
        return new Shape('u', 1, 1);
      case "bool":
        return new Shape('b', 1, 1);
      default:
        break;
    }
    if (glslType.matches("mat[234]")) {
      int n = glslType.charAt(3) - '0';
      return new Shape('f', n, n);
    }
    if (glslType.matches("[ibu]?vec[234]")) {
      char scalar = glslType.startsWith("vec") ? 'f' : glslType.charAt(0);
      return new Shape(scalar, 1, glslType.charAt(glslType.length() - 1) - '0');
    }
    return null;
  }

  /**
   * Writes {@code values} (column-major for matrices, {@code shape.components()} of them) at
   * {@code offset} of {@code block}. A misaligned or overflowing offset is a bug in the interface
   * that gave it: IllegalStateException.
   */
  public static void put(ByteBuffer block, int offset, Shape shape, double[] values) {
    if (values.length != shape.components()) {
      throw new IllegalStateException("need " + shape.components() + " values, got "
          + values.length);
    }
    if (offset < 0 || offset % shape.alignment() != 0
        || offset + shape.size() > block.capacity()) {
      throw new IllegalStateException("std140 offset " + offset + " is misaligned or outside a "
          + block.capacity() + "-byte block for a " + shape);
    }
    ByteBuffer b = block.duplicate().order(ByteOrder.LITTLE_ENDIAN);
    for (int col = 0; col < shape.columns; col++) {
      int base = offset + (shape.columns > 1 ? 16 * col : 0);
      for (int row = 0; row < shape.rows; row++) {
        double v = values[col * shape.rows + row];
        int at = base + 4 * row;
        switch (shape.scalar) {
          case 'f' -> b.putFloat(at, (float) v);
          case 'b' -> b.putInt(at, v != 0 ? 1 : 0);
          default -> b.putInt(at, (int) Math.round(v));
        }
      }
    }
  }
}
