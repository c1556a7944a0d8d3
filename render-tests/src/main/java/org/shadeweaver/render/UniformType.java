package org.shadeweaver.render;

import java.util.Arrays;
import java.util.List;

/**
 * The codes of a uniform's semantic type, read from the canonical spelling a {@link
 * org.shadeweaver.emit.ShaderVariable} carries ({@code MAT4_O2W_NOR}: kind {@code MAT4}, codes
 * {@code O2W}, {@code NOR}). What {@link SceneBinder} binds by: the kind family, the transform of a
 * matrix, the basis and interpretation of a vector.
 */
record UniformType(String kind, List<String> codes) {
  private static final String BASES = "TOWECS";

  UniformType {
    codes = List.copyOf(codes);
  }

  static UniformType of(String spelling) {
    String[] parts = spelling.split("_");
    return new UniformType(parts[0], Arrays.asList(parts).subList(1, parts.length));
  }

  boolean has(String code) {
    return codes.contains(code);
  }

  boolean isMatrix() {
    return kind.startsWith("MAT");
  }

  /** A position ({@code PNT}) vector, such as {@code VEC3_W_PNT}. */
  boolean isPoint() {
    return kind.startsWith("VEC") && has("PNT");
  }

  /** A colour ({@code RGB}) vector, such as {@code VEC3_RGB}. */
  boolean isColor() {
    return kind.startsWith("VEC") && has("RGB");
  }

  /** A matrix's transform code {@code X2Y} (X and Y bases), or null when it has none. */
  String transform() {
    for (String c : codes) {
      if (c.length() == 3
          && c.charAt(1) == '2'
          && BASES.indexOf(c.charAt(0)) >= 0
          && BASES.indexOf(c.charAt(2)) >= 0) {
        return c;
      }
    }
    return null;
  }

  /** A vector's basis code ({@code O}, {@code W}, {@code E}, ...); world when it names none. */
  String basis() {
    for (String c : codes) if (c.length() == 1 && BASES.contains(c)) return c;
    return "W";
  }
}
