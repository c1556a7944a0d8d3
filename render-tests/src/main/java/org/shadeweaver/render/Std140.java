package org.shadeweaver.render;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import org.shadeweaver.emit.Std140.Shape;

/**
 * std140 storage of GLSL uniform types (OpenGL 4.5 specification, section 7.6.2.2): scalars 4 bytes
 * aligned to 4; {@code vec2} 8 aligned to 8; {@code vec3} 12 aligned to 16; {@code vec4} 16; a
 * {@code matCxR} is C column vectors, each stored as a {@code vec4} (stride 16), aligned to 16:
 * {@code mat3} 48 bytes, {@code mat4} 64. Column-major, little endian (what SPIR-V's {@code
 * ColMajor}, {@code MatrixStride 16} decorations say). {@code int}/{@code uint} are stored as
 * 32-bit integers, {@code bool} as 0 or 1. The shapes (sizes and alignments) are weaver-core's
 * {@link org.shadeweaver.emit.Std140}, the same rules its interface layout placed the offsets by;
 * this class only writes the bytes.
 */
public final class Std140 {
  private Std140() {}

  /**
   * The shape of {@code glslType}, or null for types a uniform block cannot hold here.
   *
   * @param glslType a GLSL type such as {@code vec3}
   * @return its shape, or null
   */
  public static Shape shape(String glslType) {
    return org.shadeweaver.emit.Std140.shape(glslType);
  }

  /**
   * Writes {@code values} (column-major for matrices, {@code shape.components()} of them) at {@code
   * offset} of {@code block}. A misaligned or overflowing offset is a bug in the interface that
   * gave it: IllegalStateException.
   *
   * @param block the uniform block's bytes, little endian
   * @param offset the byte offset the interface gives
   * @param shape the value's shape
   * @param values the values
   */
  public static void put(ByteBuffer block, int offset, Shape shape, double[] values) {
    if (values.length != shape.components()) {
      throw new IllegalStateException(
          "need " + shape.components() + " values, got " + values.length);
    }
    if (offset < 0 || offset % shape.alignment() != 0 || offset + shape.size() > block.capacity()) {
      throw new IllegalStateException(
          "std140 offset "
              + offset
              + " is misaligned or outside a "
              + block.capacity()
              + "-byte block for a "
              + shape);
    }
    ByteBuffer b = block.duplicate().order(ByteOrder.LITTLE_ENDIAN);
    for (int col = 0; col < shape.columns(); col++) {
      int base = offset + (shape.columns() > 1 ? 16 * col : 0);
      for (int row = 0; row < shape.rows(); row++) {
        double v = values[col * shape.rows() + row];
        int at = base + 4 * row;
        switch (shape.scalar()) {
          case 'f' -> b.putFloat(at, (float) v);
          case 'b' -> b.putInt(at, v != 0 ? 1 : 0);
          default -> b.putInt(at, (int) Math.round(v));
        }
      }
    }
  }
}
