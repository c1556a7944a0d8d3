package org.shadeweaver.emit;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.shadeweaver.atoms.Stage;

/**
 * A target language: everything the core leaves open (the version line, how globals and the stage
 * output are declared, the built-ins atoms use that the target renamed, reserved words, where the
 * interface layout puts bindings and locations, how glslang validates it). One class per dialect;
 * atoms are written once, in the AST paper's dialect (GLSL 1.10).
 */
public abstract sealed class Profile permits Glsl110Profile, Glsl330Profile {
  /** The paper's dialect: {@code varying}, {@code gl_FragColor}, {@code texture2D}. */
  public static final Profile GLSL110 = new Glsl110Profile();

  /** The core profile: {@code in}, a declared output, {@code texture}. */
  public static final Profile GLSL330 = new Glsl330Profile();

  /**
   * GLSL 450 for SPIR-V: plain uniforms in one std140 block, samplers and varyings with explicit
   * bindings and locations.
   */
  public static final Profile VULKAN = new VulkanProfile();

  /** Descriptor set of every resource, and the bindings of the two stages' uniform blocks. */
  public static final int DESCRIPTOR_SET = 0;

  /** Binding of the vertex stage's uniform block (Vulkan). */
  public static final int VERTEX_BLOCK_BINDING = 0;

  /** Binding of the fragment stage's uniform block (Vulkan). */
  public static final int FRAGMENT_BLOCK_BINDING = 1;

  /** Samplers are bound from here up, in first-use order. */
  public static final int FIRST_SAMPLER_BINDING = 2;

  /**
   * The harness's fixed vertex layout: each mesh attribute global and its location (position,
   * normal, tangent with handedness in w, texture coordinate).
   */
  public static final Map<String, Integer> MESH_ATTRIBUTES =
      Map.of("aPosition", 0, "aNormal", 1, "aTangent", 2, "aTexCoord", 3);

  /** The fragment stage's output variable in the profiles that declare one. */
  public static final String OUTPUT_NAME = "fragColor";

  /** The names of the two stages' uniform blocks. */
  static final String VERTEX_BLOCK = "VertexUniforms";

  static final String FRAGMENT_BLOCK = "FragmentUniforms";

  private static final Set<String> RESERVED = loadReserved();

  // Built once: every weave's name allocator asks for it.
  private static final Set<String> RESERVED_WORDS = reservedWithOwnNames();

  private final String name;
  private final String versionLine;
  private final Map<String, String> builtinMacros;
  private final List<String> validatorArguments;

  Profile(
      String name,
      String versionLine,
      Map<String, String> builtinMacros,
      List<String> validatorArguments) {
    this.name = name;
    this.versionLine = versionLine;
    this.builtinMacros = builtinMacros;
    this.validatorArguments = validatorArguments;
  }

  /** {@return every profile, in the order the command line lists them} */
  public static List<Profile> all() {
    return List.of(GLSL110, GLSL330, VULKAN);
  }

  /**
   * The profile of that name, or null.
   *
   * @param name {@code glsl110}, {@code glsl330} or {@code vulkan}
   * @return the profile, or null for any other name
   */
  public static Profile named(String name) {
    for (Profile p : all()) if (p.name.equals(name)) return p;
    return null;
  }

  /** {@return the name {@code --profile} takes} */
  public String name() {
    return name;
  }

  /** {@return the first line of every shader of this profile, such as {@code #version 330}} */
  public String versionLine() {
    return versionLine;
  }

  /**
   * Built-ins the atoms' dialect uses that this target spells differently, as macros.
   *
   * @return built-in name to this target's spelling
   */
  public Map<String, String> builtinMacros() {
    return builtinMacros;
  }

  /**
   * True when plain uniforms live in a std140 block and resources have bindings (Vulkan).
   *
   * @return whether uniforms go in a block
   */
  public boolean usesBlocks() {
    return false;
  }

  /** True when vertex attributes are declared at their mesh-layout locations. */
  abstract boolean locatesAttributes();

  /** True when varyings are declared at explicit locations. */
  abstract boolean locatesVaryings();

  /**
   * The variable the fragment stage writes its color to.
   *
   * @return the output variable's name, such as {@code gl_FragColor}
   */
  public abstract String colorTarget();

  /** True when the color output is a declared variable at location 0. */
  abstract boolean declaresColorOutput();

  /** The lines that open a stage's uniforms (a block header), or "" (plain uniforms). */
  String uniformsOpen(Stage stage, int binding) {
    return "";
  }

  /** What precedes a plain uniform's type in its declaration. */
  String uniformPrefix() {
    return "uniform ";
  }

  /** The line that closes what {@link #uniformsOpen} opened, or "". */
  String uniformsClose() {
    return "";
  }

  /** What precedes a sampler's type: {@code uniform}, with a binding where the profile has one. */
  String samplerPrefix(int binding) {
    return "uniform ";
  }

  /** What precedes a stage input's type; {@code location} -1 when it has none. */
  abstract String inputPrefix(boolean attribute, int location, boolean flat);

  /** What precedes a stage output's (a vertex stage's varying) type. */
  abstract String outputPrefix(int location, boolean flat);

  /**
   * glslangValidator's arguments before the file name, for a fragment stage.
   *
   * @return the arguments
   */
  public List<String> validatorArguments() {
    return validatorArguments;
  }

  /**
   * glslangValidator's arguments before the file name, for the given stage.
   *
   * @param stage the stage the file holds
   * @return the arguments
   */
  public List<String> validatorArguments(Stage stage) {
    if (stage == Stage.FRAGMENT) return validatorArguments;
    return validatorArguments.stream().map(a -> a.equals("frag") ? "vert" : a).toList();
  }

  /**
   * Names generated code must never take: keywords, built-ins, and this profile's own names.
   *
   * @return the reserved names, unmodifiable
   */
  public Set<String> reservedWords() {
    return RESERVED_WORDS;
  }

  /** The built-ins the GLSL 3.30 and 4.50 targets spell differently from GLSL 1.10. */
  static Map<String, String> renamedBuiltins() {
    return Map.of(
        "texture2D",
        "texture",
        "textureCube",
        "texture",
        "texture2DProj",
        "textureProj",
        "texture2DLod",
        "textureLod",
        "textureCubeLod",
        "textureLod",
        "texture2DProjLod",
        "textureProjLod");
  }

  private static Set<String> reservedWithOwnNames() {
    Set<String> out = new HashSet<>(RESERVED);
    out.add(OUTPUT_NAME);
    out.add(FRAGMENT_BLOCK);
    out.add(VERTEX_BLOCK);
    return Set.copyOf(out);
  }

  private static Set<String> loadReserved() {
    try (InputStream in = Profile.class.getResourceAsStream("glsl-reserved.txt")) {
      if (in == null) throw new IllegalStateException("glsl-reserved.txt is missing from the jar");
      Set<String> words = new HashSet<>();
      for (String line : new String(in.readAllBytes(), StandardCharsets.UTF_8).split("\n")) {
        if (line.startsWith("#")) continue;
        for (String w : line.trim().split("\\s+")) if (!w.isEmpty()) words.add(w);
      }
      return Set.copyOf(words);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  @Override
  public String toString() {
    return name;
  }
}
