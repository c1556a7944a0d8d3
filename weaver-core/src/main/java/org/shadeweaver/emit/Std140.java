package org.shadeweaver.emit;

/**
 * std140 storage of GLSL uniform types (OpenGL 4.5 specification, section 7.6.2.2): scalars 4 bytes
 * aligned to 4; {@code vec2} 8 aligned to 8; {@code vec3} 12 aligned to 16; {@code vec4} 16; a
 * {@code matCxR} is C column vectors, each stored as a {@code vec4} (stride 16), aligned to 16:
 * {@code mat3} 48 bytes, {@code mat4} 64. The interface layout places uniforms with these rules and
 * the renderer writes the bytes with the same shapes, so the two cannot disagree.
 */
public final class Std140 {
  private Std140() {}

  /**
   * The shape of a GLSL type: scalar kind ({@code f}, {@code i}, {@code u}, {@code b}), columns (1
   * for non-matrices) and rows.
   *
   * @param scalar the scalar kind: {@code f}, {@code i}, {@code u} or {@code b}
   * @param columns 1 for scalars and vectors, the column count for matrices
   * @param rows components of a vector, rows of a matrix
   */
  public record Shape(char scalar, int columns, int rows) {
    /** {@return the number of scalars in the type} */
    public int components() {
      return columns * rows;
    }

    /**
     * Bytes the type occupies in a std140 block.
     *
     * @return the size in bytes
     */
    public int size() {
      return columns > 1 ? 16 * columns : 4 * rows;
    }

    /**
     * The std140 base alignment in bytes.
     *
     * @return the alignment in bytes
     */
    public int alignment() {
      return columns > 1 || rows >= 3 ? 16 : 4 * rows;
    }
  }

  /**
   * The shape of {@code glslType}, or null for types a uniform block here cannot hold.
   *
   * @param glslType a GLSL type such as {@code vec3} or {@code mat4}
   * @return its shape, or null
   */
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

  /** The offset at which a member of {@code glslType} goes after {@code end} bytes. */
  static int place(int end, String glslType) {
    int align = alignment(glslType);
    return (end + align - 1) / align * align;
  }

  static int size(String glslType) {
    Shape s = shape(glslType);
    return s == null ? 16 : s.size();
  }

  private static int alignment(String glslType) {
    Shape s = shape(glslType);
    return s == null ? 16 : s.alignment();
  }

  /** A block's size: its end rounded up to a vec4, as std140 rounds a block. */
  static int blockSize(int end) {
    return (end + 15) / 16 * 16;
  }
}
