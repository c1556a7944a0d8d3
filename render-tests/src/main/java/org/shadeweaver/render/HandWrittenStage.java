package org.shadeweaver.render;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.GlobalKind;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.emit.ShaderInterface;
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.validate.GlslangValidator;

/**
 * A hand-written Vulkan GLSL stage, compiled with glslang, and the interface a scene binds it by,
 * the same way it binds a woven stage: each uniform and sampler is typed by the atom library's
 * global of the same name ({@code matO2W} is a {@code MAT4_O2W}, {@code lightPos_w} a {@code
 * VEC3_W_PNT}); a name the library does not know is typed by its GLSL type alone ({@code VEC3},
 * {@code FLOAT}), so only a scene {@code uniform} statement or a default gives it a value. Offsets,
 * block sizes and bindings are glslang's reflection of the compiled code ({@code -V -l -q}: only
 * what the code reads); input and output locations are read from the SPIR-V ({@link
 * SpirvInterface}).
 *
 * <p>The harness's fixed layout is checked here, each problem reported at the declaration: one
 * std140 uniform block per stage at set 0, binding 0 for the vertex stage and 1 for the fragment
 * stage; samplers ({@code sampler2D}, {@code samplerCube}) from binding 2; vertex inputs at
 * locations 0 to 3 (position vec3, normal vec3, tangent vec4, texture coordinate vec2); a {@code
 * vec4} colour output at location 0; no arrays, structs or {@code row_major} members in the block;
 * a uniform whose GLSL type does not fit its library global's type (a {@code vec3} {@code matO2W}).
 * {@link #checkLinked} matches the fragment inputs to the vertex outputs.
 */
public final class HandWrittenStage {
  private static final Map<String, String> GL_TYPES =
      Map.ofEntries(
          Map.entry("1406", "float"),
          Map.entry("8b50", "vec2"),
          Map.entry("8b51", "vec3"),
          Map.entry("8b52", "vec4"),
          Map.entry("1404", "int"),
          Map.entry("8b53", "ivec2"),
          Map.entry("8b54", "ivec3"),
          Map.entry("8b55", "ivec4"),
          Map.entry("1405", "uint"),
          Map.entry("8dc6", "uvec2"),
          Map.entry("8dc7", "uvec3"),
          Map.entry("8dc8", "uvec4"),
          Map.entry("8b56", "bool"),
          Map.entry("8b57", "bvec2"),
          Map.entry("8b58", "bvec3"),
          Map.entry("8b59", "bvec4"),
          Map.entry("8b5a", "mat2"),
          Map.entry("8b5b", "mat3"),
          Map.entry("8b5c", "mat4"),
          Map.entry("8b5e", "sampler2D"),
          Map.entry("8b60", "samplerCube"));

  private static final Pattern ENTRY =
      Pattern.compile(
          "^(\\S+): offset (-?\\d+), type ([0-9a-fA-F]+), size (\\d+), index -?\\d+, binding (-?\\d+)");

  private final SourceFile source;
  private final Stage stage;
  private final byte[] spirv;
  private final ShaderInterface shaderInterface;
  private final SpirvInterface io;

  private HandWrittenStage(
      SourceFile source,
      Stage stage,
      byte[] spirv,
      ShaderInterface shaderInterface,
      SpirvInterface io) {
    this.source = source;
    this.stage = stage;
    this.spirv = spirv;
    this.shaderInterface = shaderInterface;
    this.io = io;
  }

  /**
   * The source file as read.
   *
   * @return the source
   */
  public SourceFile source() {
    return source;
  }

  /** {@return a copy of the SPIR-V glslang compiled the stage to} */
  public byte[] spirv() {
    return spirv.clone();
  }

  /**
   * What the stage reads, typed by the library, as {@link RenderInputs#prepare} binds it.
   *
   * @return the interface
   */
  public ShaderInterface shaderInterface() {
    return shaderInterface;
  }

  /**
   * Reads, compiles and reflects {@code file} as a Vulkan {@code stage}; null after reporting a
   * problem (an unreadable file, glslang's errors at their lines, a layout the harness cannot feed,
   * a uniform that does not fit its library global).
   *
   * @param file the GLSL file
   * @param stage the stage it is
   * @param library the atoms, whose globals type the uniforms by name
   * @param diagnostics where problems are reported
   * @return the compiled stage, or null
   */
  public static HandWrittenStage compile(
      Path file, Stage stage, AtomLibrary library, Diagnostics diagnostics) {
    SourceFile source = SourceFile.read(file, diagnostics);
    if (source == null) return null;
    diagnostics.register(source);
    String flag = stage == Stage.VERTEX ? "vert" : "frag";
    GlslangValidator.Result r =
        new GlslangValidator().validate(source.text(), List.of("-V", "-l", "-q", "-S", flag), true);
    if (r.status() == GlslangValidator.Status.TOOL_MISSING) {
      diagnostics.error(DiagnosticCode.VALIDATION_TOOL_MISSING, source.at(1, 1), r.output());
      return null;
    }
    if (!r.accepted() || r.spirv() == null) {
      rejected(source, stage, r.output(), diagnostics);
      return null;
    }
    Builder b = new Builder(source, stage, library, diagnostics);
    b.reflection(r.output());
    SpirvInterface io = SpirvInterface.read(r.spirv());
    b.io(io);
    if (b.failed) return null;
    // In the order a woven interface lists them: by role, then block offset, binding, location.
    b.variables.sort(
        java.util.Comparator.comparing(ShaderVariable::role)
            .thenComparingInt(x -> x.offset() + x.binding() + x.location()));
    return new HandWrittenStage(
        source,
        stage,
        r.spirv(),
        new ShaderInterface(
            "vulkan", stage.name().toLowerCase(Locale.ROOT), b.variables, b.blockSize),
        io);
  }

  /**
   * Matches the fragment stage's inputs to the vertex stage's outputs by location and type; reports
   * each unmatched input at its declaration. True when all match.
   *
   * @param vertex the hand-written vertex stage
   * @param fragment the hand-written fragment stage
   * @param diagnostics where unmatched inputs are reported
   * @return whether every input is matched
   */
  public static boolean checkLinked(
      HandWrittenStage vertex, HandWrittenStage fragment, Diagnostics diagnostics) {
    boolean ok = true;
    for (SpirvInterface.Variable in : fragment.io.inputs()) {
      SpirvInterface.Variable out = vertex.io.output(in.location());
      String problem =
          out == null
              ? "the vertex stage "
                  + vertex.source.path()
                  + " writes nothing at location "
                  + in.location()
              : !out.glslType().equals(in.glslType())
                  ? "the vertex stage writes a "
                      + out.glslType()
                      + " '"
                      + out.name()
                      + "' at location "
                      + in.location()
                  : null;
      if (problem != null) {
        diagnostics.error(
            DiagnosticCode.SCENE_TYPE_MISMATCH,
            declaration(fragment.source, in.name()),
            "fragment input '"
                + in.name()
                + "' ("
                + in.glslType()
                + ", location "
                + in.location()
                + "): "
                + problem);
        ok = false;
      }
    }
    return ok;
  }

  /** glslang's {@code ERROR: FILE:LINE: message} lines, each at its line of the source. */
  private static void rejected(SourceFile source, Stage stage, String output, Diagnostics d) {
    Pattern line = Pattern.compile("^ERROR: (?:[^:]*:)?(\\d+): (.*)$");
    boolean any = false;
    for (String l : output.split("\n")) {
      Matcher m = line.matcher(l.strip());
      if (!m.matches()) continue;
      int n = Integer.parseInt(m.group(1));
      if (n < 1 || n > source.lines().size()) continue;
      d.error(
          DiagnosticCode.VALIDATION_REJECTED, source.at(n, 1), "glslangValidator: " + m.group(2));
      any = true;
    }
    if (!any) {
      d.error(
          DiagnosticCode.VALIDATION_REJECTED,
          source.at(1, 1),
          "glslangValidator did not"
              + " compile the "
              + stage.name().toLowerCase(Locale.ROOT)
              + " stage: "
              + output);
    }
  }

  /** Where {@code name} is first written outside a line comment (line 1 when nowhere). */
  static Position declaration(SourceFile source, String name) {
    if (!name.isEmpty()) {
      Pattern word =
          Pattern.compile("(?<![A-Za-z0-9_])" + Pattern.quote(name) + "(?![A-Za-z0-9_])");
      List<String> lines = source.lines();
      for (int i = 0; i < lines.size(); i++) {
        String l = lines.get(i);
        int comment = l.indexOf("//");
        Matcher m = word.matcher(comment < 0 ? l : l.substring(0, comment));
        if (m.find()) return source.at(i + 1, m.start() + 1);
      }
    }
    return source.at(1, 1);
  }

  /** Collects the variables and reports problems. */
  private static final class Builder {
    final SourceFile source;
    final Stage stage;
    final AtomLibrary library;
    final Diagnostics diagnostics;
    final List<ShaderVariable> variables = new ArrayList<>();
    int blockSize;
    boolean failed;

    Builder(SourceFile source, Stage stage, AtomLibrary library, Diagnostics diagnostics) {
      this.source = source;
      this.stage = stage;
      this.library = library;
      this.diagnostics = diagnostics;
    }

    /** The "Uniform reflection:" and "Uniform block reflection:" sections. */
    void reflection(String output) {
      Map<String, String[]> uniforms = new LinkedHashMap<>();
      Map<String, String[]> blocks = new LinkedHashMap<>();
      Map<String, String[]> section = null;
      for (String line : output.split("\n")) {
        String l = line.strip();
        if (l.endsWith("reflection:")) {
          section =
              l.equals("Uniform reflection:")
                  ? uniforms
                  : l.equals("Uniform block reflection:") ? blocks : null;
          continue;
        }
        Matcher m = ENTRY.matcher(l);
        if (section != null && m.find()) {
          section.put(
              m.group(1),
              new String[] {
                m.group(2), m.group(3).toLowerCase(Locale.ROOT), m.group(4), m.group(5)
              });
        }
      }
      int expected =
          stage == Stage.VERTEX
              ? HarnessInterface.VERTEX_UNIFORMS_BINDING
              : HarnessInterface.FRAGMENT_UNIFORMS_BINDING;
      if (blocks.size() > 1) {
        error(
            declaration(source, blocks.keySet().toArray(new String[0])[1]),
            "the harness feeds"
                + " one uniform block per stage; this stage declares "
                + String.join(", ", blocks.keySet()));
      }
      for (Map.Entry<String, String[]> e : blocks.entrySet()) {
        int binding = Integer.parseInt(e.getValue()[3]);
        if (binding != expected) {
          error(
              declaration(source, e.getKey()),
              "the "
                  + stageName()
                  + " stage's uniform block must"
                  + " be at binding "
                  + expected
                  + " (set "
                  + HarnessInterface.DESCRIPTOR_SET
                  + "), not "
                  + binding);
        }
        blockSize = Integer.parseInt(e.getValue()[2]);
      }
      for (Map.Entry<String, String[]> e : uniforms.entrySet())
        uniform(e.getKey(), e.getValue(), blocks);
    }

    private void uniform(String reflected, String[] f, Map<String, String[]> blocks) {
      String name = reflected;
      for (String block : blocks.keySet()) {
        if (name.startsWith(block + ".")) name = name.substring(block.length() + 1);
      }
      Position at = declaration(source, name.replaceAll("[.\\[].*", ""));
      int offset = Integer.parseInt(f[0]);
      String glsl = GL_TYPES.get(f[1]);
      int size = Integer.parseInt(f[2]);
      int binding = Integer.parseInt(f[3]);
      if (name.contains(".") || name.contains("[") || size != 1) {
        error(
            at,
            "'"
                + reflected
                + "': the renderer binds plain uniforms of the standard types,"
                + " not arrays or struct members");
        return;
      }
      if (glsl == null) {
        error(at, "uniform '" + name + "' has a type (GL 0x" + f[1] + ") the renderer cannot bind");
        return;
      }
      boolean sampler = glsl.startsWith("sampler");
      if (sampler && binding < HarnessInterface.FIRST_SAMPLER_BINDING) {
        error(
            at,
            "sampler '"
                + name
                + "' must be at binding "
                + HarnessInterface.FIRST_SAMPLER_BINDING
                + " or above ("
                + HarnessInterface.VERTEX_UNIFORMS_BINDING
                + " and "
                + HarnessInterface.FRAGMENT_UNIFORMS_BINDING
                + " are the uniform blocks), not "
                + binding);
        return;
      }
      String semantic = semanticType(name, glsl, at);
      if (semantic == null) return;
      variables.add(
          new ShaderVariable(
              name,
              sampler ? ShaderVariable.Role.SAMPLER : ShaderVariable.Role.UNIFORM,
              semantic,
              glsl,
              List.of(source.path()),
              sampler ? binding : -1,
              -1,
              sampler ? -1 : offset,
              false));
    }

    /** The library global's type when it fits {@code glsl}; the GLSL type's kind otherwise. */
    private String semanticType(String name, String glsl, Position at) {
      Global g = library.global(name);
      if (g == null || g.kind() != GlobalKind.UNIFORM) return bare(glsl);
      String storage = g.type().storage();
      boolean fits =
          storage.equals(glsl)
              || storage.matches("mat[234]") && glsl.matches("mat[234]")
              || storage.matches("vec[234]") && glsl.matches("vec[234]");
      if (!fits) {
        error(
            at,
            "'"
                + name
                + "' is a "
                + glsl
                + " here, but the atom library's global '"
                + name
                + "' is a "
                + g.type()
                + " ("
                + storage
                + "); the scene binds uniforms by the"
                + " library's types, so declare it as "
                + storage
                + " or rename it");
        return null;
      }
      return g.type().toString();
    }

    private static String bare(String glsl) {
      return switch (glsl) {
        case "sampler2D" -> "TEX2D";
        case "samplerCube" -> "TEXCUBE";
        case "float", "int", "bool" -> glsl.toUpperCase(Locale.ROOT);
        case "uint" -> "INT";
        default -> glsl.replaceFirst("^[iub]?vec", "VEC").replaceFirst("^mat", "MAT");
      };
    }

    /** Inputs, outputs and block layout from the SPIR-V. */
    void io(SpirvInterface io) {
      if (io.rowMajorMember()) {
        error(
            source.at(1, 1),
            "a uniform block member is row_major; the renderer writes std140"
                + " matrices column-major");
      }
      if (stage == Stage.VERTEX) {
        for (SpirvInterface.Variable v : io.inputs()) {
          Position at = declaration(source, v.name());
          HarnessInterface.Attribute attribute = HarnessInterface.Attribute.at(v.location());
          if (attribute == null) {
            error(
                at,
                "vertex input '"
                    + v.name()
                    + "' is at location "
                    + v.location()
                    + "; the"
                    + " harness's mesh has "
                    + meshLocations());
          } else if (!v.glslType().matches("float|vec[234]")) {
            error(
                at,
                "vertex input '"
                    + v.name()
                    + "' is a "
                    + v.glslType()
                    + "; the harness's"
                    + " location "
                    + v.location()
                    + " is a "
                    + attribute.glslType());
          } else {
            variables.add(
                new ShaderVariable(
                    v.name(),
                    ShaderVariable.Role.ATTRIBUTE,
                    bare(v.glslType()),
                    v.glslType(),
                    List.of(),
                    -1,
                    v.location(),
                    -1,
                    false));
          }
        }
        for (SpirvInterface.Variable v : io.outputs()) {
          variables.add(
              new ShaderVariable(
                  v.name(),
                  ShaderVariable.Role.VARYING,
                  bare(v.glslType()),
                  v.glslType(),
                  List.of(),
                  -1,
                  v.location(),
                  -1,
                  false));
        }
        return;
      }
      for (SpirvInterface.Variable v : io.inputs()) {
        variables.add(
            new ShaderVariable(
                v.name(),
                ShaderVariable.Role.VARYING,
                bare(v.glslType()),
                v.glslType(),
                List.of(),
                -1,
                v.location(),
                -1,
                false));
      }
      SpirvInterface.Variable color = io.output(0);
      if (color == null || !color.glslType().equals("vec4")) {
        error(
            color == null ? source.at(1, 1) : declaration(source, color.name()),
            "the harness"
                + " reads a vec4 colour at output location 0"
                + (color == null
                    ? ", which this" + " fragment stage does not write"
                    : ", not a " + color.glslType()));
      } else {
        variables.add(
            new ShaderVariable(
                color.name(),
                ShaderVariable.Role.OUTPUT,
                "VEC4_RGB",
                "vec4",
                List.of(),
                -1,
                0,
                -1,
                false));
      }
    }

    /** "locations 0 to 3 (aPosition vec3, ...)". */
    private static String meshLocations() {
      HarnessInterface.Attribute[] all = HarnessInterface.Attribute.values();
      StringBuilder s =
          new StringBuilder(
              "locations " + all[0].location() + " to " + all[all.length - 1].location() + " (");
      for (HarnessInterface.Attribute a : all) {
        s.append(a.ordinal() > 0 ? ", " : "").append(a.global()).append(' ').append(a.glslType());
      }
      return s.append(')').toString();
    }

    private String stageName() {
      return stage.name().toLowerCase(Locale.ROOT);
    }

    private void error(Position at, String message) {
      failed = true;
      diagnostics.error(DiagnosticCode.SCENE_TYPE_MISMATCH, at, message);
    }
  }
}
