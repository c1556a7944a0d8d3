package org.shadeweaver.atoms;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.HashSet;
import java.util.Set;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.types.TypeRegistry;

/**
 * Why a name may not be used in an atom's interface as it is. A woven shader declares every global
 * under its own name, next to the type macros, the GLSL built-ins and what the profile declares
 * itself; ports are renamed by the weaver, but a renamed port takes the body's every use of the
 * name with it. So each name of an atom file is checked at load, against the grammar's words
 * ({@code glsl-keywords.txt}), the built-in functions and the names woven shaders declare (the
 * profiles' reserved words, {@code main}), the reserved prefixes {@code gl_} and {@code __}, and
 * the type names of the registry, which are macros in the woven shader.
 */
enum ReservedNames {
  /** Free to use. */
  NONE,
  /** A keyword, type or reserved word of GLSL: never an identifier. */
  KEYWORD,
  /** A semantic type, written as a {@code #define} macro in the woven shader. */
  TYPE_MACRO,
  /** A built-in function: a global of its name hides it from every body. */
  BUILT_IN,
  /** {@code gl_...} or holding {@code __}: GLSL reserves these for the implementation. */
  RESERVED_PREFIX,
  /** A name the woven shader declares itself: {@code main}, the output, the uniform blocks. */
  PROFILE_NAME;

  private static final Set<String> KEYWORDS = words("glsl-keywords.txt");
  private static final Set<String> RESERVED_FILE = words("/org/shadeweaver/emit/glsl-reserved.txt");
  private static final Set<String> PROFILE_NAMES = profileNames();

  /** What {@code name} clashes with, the grammar first. */
  static ReservedNames of(String name, TypeRegistry types) {
    if (KEYWORDS.contains(name)) return KEYWORD;
    if (name.startsWith("gl_") || name.contains("__")) return RESERVED_PREFIX;
    if (PROFILE_NAMES.contains(name)) return PROFILE_NAME;
    if (RESERVED_FILE.contains(name)) return BUILT_IN;
    if (types.looksLikeType(name) && types.parse(name, null, null) != null) return TYPE_MACRO;
    return NONE;
  }

  /** How a message says what the name is: "a GLSL keyword". */
  String describe() {
    return switch (this) {
      case NONE -> "free";
      case KEYWORD -> "a GLSL keyword or type name";
      case TYPE_MACRO -> "a semantic type, which is a macro in the woven shader";
      case BUILT_IN -> "a GLSL built-in function";
      case RESERVED_PREFIX -> "reserved by GLSL (names starting with gl_ or holding __)";
      case PROFILE_NAME -> "declared by every woven shader itself";
    };
  }

  /** The profiles' own names: what they reserve beyond GLSL's words, and {@code main}. */
  private static Set<String> profileNames() {
    Set<String> out = new HashSet<>();
    out.add("main");
    for (Profile p : Profile.all()) {
      for (String w : p.reservedWords())
        if (!RESERVED_FILE.contains(w) && !KEYWORDS.contains(w)) out.add(w);
    }
    return Set.copyOf(out);
  }

  private static Set<String> words(String resource) {
    try (InputStream in = ReservedNames.class.getResourceAsStream(resource)) {
      if (in == null) throw new IllegalStateException(resource + " is missing from the jar");
      Set<String> out = new HashSet<>();
      for (String line : new String(in.readAllBytes(), StandardCharsets.UTF_8).split("\n")) {
        if (line.startsWith("#")) continue;
        for (String w : line.trim().split("\\s+")) if (!w.isEmpty()) out.add(w);
      }
      return Set.copyOf(out);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }
}
