package org.shadeweaver.render;

import static org.shadeweaver.render.JsonLines.field;
import static org.shadeweaver.render.JsonLines.inline;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.shadeweaver.emit.Profile;

/**
 * The interface between this module and the C harness {@code weaver-render}, written once: the
 * vertex layout, the descriptor bindings, the binary file headers (mesh, texture, output image),
 * the timings file, the lines the harness prints for its caller, and its exit codes. Where
 * weaver-core already fixes a fact (the descriptor set, the uniform block and sampler bindings, the
 * mesh attributes' locations: {@link Profile}) it is read from there.
 *
 * <p>The Java writers and readers ({@link Mesh}, {@link MeshBuilder}, {@link Texture}, {@link
 * RenderedImage}, {@link RenderInputs}, {@link RenderJob}, {@link HandWrittenStage}, {@link
 * WeaverRender}) take the facts from here; {@link #cHeader} generates {@link #HEADER}, which the
 * harness's C sources include, and {@link #json} generates {@link #JSON}, which the harness's
 * Python tests and {@code scripts/bench-report} read. Both files are checked in; {@code
 * HarnessInterfaceTest} fails while either differs from this description and rewrites them with
 * {@code -Dweaver.update=true} ({@link #REGENERATE}), as does {@link #main} with {@code --write}.
 *
 * <p>Every number in the files is little endian; floats are IEEE 754 binary32, counts and sizes
 * unsigned 32-bit.
 */
public final class HarnessInterface {
  private HarnessInterface() {}

  /** The generated C header, from the repository root. */
  public static final Path HEADER = Path.of("render-tests/harness/src/harness_interface.h");

  /** The generated JSON the scripts read, from the repository root. */
  public static final Path JSON = Path.of("render-tests/harness/harness_interface.json");

  /** The command that rewrites both generated files. */
  public static final String REGENERATE =
      "mvn -B -o -q -pl atoms,weaver-core,render-tests -am test"
          + " -Dtest=HarnessInterfaceTest -Dsurefire.failIfNoSpecifiedTests=false"
          + " -Dweaver.update=true";

  /** Bytes of a float. */
  public static final int FLOAT_BYTES = 4;

  /** Bytes of a u32: a header field, an index. */
  public static final int U32_BYTES = 4;

  // ------------------------------------------------------------------------------ vertex layout

  /**
   * The mesh's vertex attributes, in location order, interleaved in one vertex buffer of floats.
   * The attribute global and its location are weaver-core's {@link Profile#MESH_ATTRIBUTES}.
   */
  public enum Attribute {
    /** The object-space position. */
    POSITION("position", "aPosition", 3, "position"),
    /** The unit object-space normal. */
    NORMAL("normal", "aNormal", 3, "unit normal"),
    /** The unit object-space tangent, its handedness (+1 or -1) in w. */
    TANGENT("tangent", "aTangent", 4, "unit tangent, handedness in w"),
    /** The texture coordinate. */
    TEXCOORD("texcoord", "aTexCoord", 2, "texture coordinate");

    private final String key;
    private final String global;
    private final int components;
    private final String meaning;

    Attribute(String key, String global, int components, String meaning) {
      this.key = key;
      this.global = global;
      this.components = components;
      this.meaning = meaning;
    }

    /**
     * Its name in the JSON and in messages.
     *
     * @return the key
     */
    public String key() {
      return key;
    }

    /**
     * The woven shader's attribute global.
     *
     * @return the global's name, such as {@code aPosition}
     */
    public String global() {
      return global;
    }

    /**
     * {@return the attribute's location, the same in the mesh layout and the woven vertex shader}
     */
    public int location() {
      return Profile.MESH_ATTRIBUTES.get(global);
    }

    /**
     * Floats it takes.
     *
     * @return the number of floats
     */
    public int components() {
      return components;
    }

    /**
     * Floats before it in a vertex.
     *
     * @return the number of floats before it
     */
    public int offset() {
      int o = 0;
      for (Attribute a : values()) {
        if (a == this) return o;
        o += a.components;
      }
      throw new AssertionError();
    }

    /** {@return the bytes before it in a vertex} */
    public int byteOffset() {
      return offset() * FLOAT_BYTES;
    }

    /**
     * {@code vec3} and so on: what a vertex shader declares at its location.
     *
     * @return the GLSL type
     */
    public String glslType() {
      return "vec" + components;
    }

    /**
     * The Vulkan vertex attribute format.
     *
     * @return the format, such as {@code VK_FORMAT_R32G32B32_SFLOAT}
     */
    public String vulkanFormat() {
      StringBuilder f = new StringBuilder("VK_FORMAT_");
      for (int i = 0; i < components; i++) f.append("RGBA".charAt(i)).append(8 * FLOAT_BYTES);
      return f.append("_SFLOAT").toString();
    }

    /** {@return what it holds, for the generated files' comments} */
    public String meaning() {
      return meaning;
    }

    /**
     * The attribute at {@code location}, or null.
     *
     * @param location a vertex attribute location
     * @return the attribute, or null
     */
    public static Attribute at(int location) {
      for (Attribute a : values()) if (a.location() == location) return a;
      return null;
    }
  }

  /** Floats per vertex. */
  public static final int VERTEX_FLOATS = vertexFloats();

  /** Bytes per vertex. */
  public static final int VERTEX_STRIDE = VERTEX_FLOATS * FLOAT_BYTES;

  /** Bytes per index (u32, a triangle list). */
  public static final int INDEX_BYTES = U32_BYTES;

  private static int vertexFloats() {
    Set<String> globals = new HashSet<>();
    int floats = 0;
    for (Attribute a : Attribute.values()) {
      Integer location = Profile.MESH_ATTRIBUTES.get(a.global);
      if (location == null || location != a.ordinal()) {
        throw new IllegalStateException(
            "the harness's attribute "
                + a.global
                + " is at location "
                + a.ordinal()
                + ", weaver-core's Profile.MESH_ATTRIBUTES says "
                + location);
      }
      globals.add(a.global);
      floats += a.components;
    }
    if (!globals.equals(Profile.MESH_ATTRIBUTES.keySet())) {
      throw new IllegalStateException(
          "Profile.MESH_ATTRIBUTES "
              + Profile.MESH_ATTRIBUTES
              + " has attributes the harness's vertex layout lacks");
    }
    return floats;
  }

  // ----------------------------------------------------------------------------------- bindings

  /** The descriptor set of every resource. */
  public static final int DESCRIPTOR_SET = Profile.DESCRIPTOR_SET;

  /** The vertex stage's uniform block, the bytes of {@code --vs-uniforms}. */
  public static final int VERTEX_UNIFORMS_BINDING = Profile.VERTEX_BLOCK_BINDING;

  /** The fragment stage's uniform block, the bytes of {@code --fs-uniforms}. */
  public static final int FRAGMENT_UNIFORMS_BINDING = Profile.FRAGMENT_BLOCK_BINDING;

  /**
   * Samplers are bound from here up (the weaver's and a hand-written pair's convention; the harness
   * takes a sampler at any binding the uniform blocks leave free).
   */
  public static final int FIRST_SAMPLER_BINDING = Profile.FIRST_SAMPLER_BINDING;

  /** The shadow pre-pass's uniform block ({@code --shadow-uniforms}), in that pass's own set. */
  public static final int SHADOW_UNIFORMS_BINDING = 0;

  // -------------------------------------------------------------------------------------- files

  /**
   * A binary file's header: an 8-byte magic (ASCII, NUL padded), then u32 fields.
   *
   * @param key its name in the JSON and the C macros
   * @param payload what follows the header, in words
   * @param magic the 8-byte magic, NUL padded
   * @param fields the u32 fields after the magic, in order
   */
  public record Header(String key, String magic, List<String> fields, String payload) {
    /**
     * Copies the fields.
     *
     * @param key its name in the JSON and the C macros
     * @param magic the 8-byte magic, NUL padded
     * @param fields the u32 fields after the magic, in order
     * @param payload what follows the header, in words
     */
    public Header {
      fields = List.copyOf(fields);
    }

    /** {@return the magic as the bytes a file starts with} */
    public byte[] magicBytes() {
      return magic.getBytes(StandardCharsets.US_ASCII);
    }

    /** {@return the bytes of the whole header: the magic and the fields} */
    public int headerBytes() {
      return magic.length() + U32_BYTES * fields.size();
    }

    /**
     * The byte offset of {@code field}.
     *
     * @param field one of the header's fields
     * @return its offset in bytes from the file's start
     */
    public int offset(String field) {
      int i = fields.indexOf(field);
      if (i < 0) throw new IllegalArgumentException(key + " has no field " + field);
      return magic.length() + U32_BYTES * i;
    }

    /**
     * The magic without its NUL padding, {@code WVMESH1}: what messages call the format.
     *
     * @return the format's name
     */
    public String label() {
      return magic.replace("\0", "");
    }

    /**
     * The magic as messages quote it: a NUL written {@code \0}.
     *
     * @return the quoted magic
     */
    public String magicText() {
      return magic.replace("\0", "\\0");
    }

    /**
     * A little-endian buffer of the header and {@code payloadBytes} more, the header written (one
     * value per field) and the position after it.
     *
     * @param payloadBytes the bytes of payload the buffer also holds
     * @param values one value per field, in order
     * @return the buffer, positioned after the header
     */
    public ByteBuffer start(int payloadBytes, int... values) {
      if (values.length != fields.size()) {
        throw new IllegalArgumentException(key + " has " + fields.size() + " fields");
      }
      ByteBuffer b =
          ByteBuffer.allocate(headerBytes() + payloadBytes).order(ByteOrder.LITTLE_ENDIAN);
      b.put(magicBytes());
      for (int v : values) b.putInt(v);
      return b;
    }

    /**
     * True when {@code bytes} hold the whole header and start with the magic.
     *
     * @param bytes a file's content
     * @return whether it starts with this header
     */
    public boolean matches(byte[] bytes) {
      return bytes.length >= headerBytes()
          && new String(bytes, 0, magic.length(), StandardCharsets.US_ASCII).equals(magic);
    }

    /**
     * The unsigned value of {@code field} in {@code bytes}.
     *
     * @param bytes a file's content, matching this header
     * @param field one of the header's fields
     * @return the field's value
     */
    public long field(byte[] bytes, String field) {
      return Integer.toUnsignedLong(
          ByteBuffer.wrap(bytes).order(ByteOrder.LITTLE_ENDIAN).getInt(offset(field)));
    }
  }

  /** Bytes of an RGBA float texel: a texture's texels and the output image's pixels. */
  public static final int TEXEL_BYTES = 4 * FLOAT_BYTES;

  /** The Vulkan format of those texels (textures and the colour target). */
  public static final String TEXEL_FORMAT = "VK_FORMAT_R32G32B32A32_SFLOAT";

  /** Layers of a 2D texture and of a cube map (+X, -X, +Y, -Y, +Z, -Z). */
  public static final int TEXTURE_LAYERS_2D = 1;

  /** Layers of a cube map: one per face. */
  public static final int TEXTURE_LAYERS_CUBE = 6;

  /** The mesh ({@code --mesh}). */
  public static final Header MESH =
      new Header(
          "mesh",
          "WVMESH1\0",
          List.of("vertexCount", "indexCount"),
          "vertexCount vertices of VERTEX_STRIDE bytes, then indexCount u32 indices (a triangle list)");

  /** A texture ({@code --texture}). */
  public static final Header TEXTURE =
      new Header(
          "texture",
          "WVTEX1\0\0",
          List.of("width", "height", "layers"),
          "width*height*layers RGBA float texels, layer by layer, rows top to bottom");

  /** The output image ({@code --out}). */
  public static final Header IMAGE =
      new Header(
          "image",
          "WVIMG1\0\0",
          List.of("width", "height"),
          "width*height RGBA float pixels, rows top to bottom");

  /**
   * The binary file headers.
   *
   * @return the mesh, texture and image headers
   */
  public static List<Header> headers() {
    return List.of(MESH, TEXTURE, IMAGE);
  }

  /**
   * The timings file ({@code --timings}): a line {@code FRAME N CPU MS GPU MS} per frame (GPU
   * {@code noGpu} when the device has no timestamps), then {@code MEDIAN MS}; {@code decimals}
   * digits after the point.
   *
   * @param frame the per-frame line's first word
   * @param cpu the CPU time's key
   * @param gpu the GPU time's key
   * @param noGpu the GPU time printed when the device has no timestamps
   * @param median the median line's first word
   * @param decimals the digits after the point
   */
  public record Timings(
      String frame, String cpu, String gpu, String noGpu, String median, int decimals) {
    /**
     * The median line's start.
     *
     * @return the prefix
     */
    public String medianPrefix() {
      return median + " ";
    }
  }

  /** The timings file's words, as the harness writes them and the scripts read them. */
  public static final Timings TIMINGS =
      new Timings("frame", "cpu_ms", "gpu_ms", "-1", "median_cpu_ms", 6);

  // ------------------------------------------------------------------------- output and exits

  /** The lines weaver-render prints on stdout for its caller, each a prefix and a value. */
  public enum OutputLine {
    /** The device, its driver and API versions. */
    DEVICE("device: ", "the device, its driver and API versions"),
    /** The driver's own description, when it gives one. */
    DRIVER_INFO("driver-info: ", "the driver's own description, when it gives one"),
    /** How many floats of the image are NaN or infinite (a render with any fails). */
    NONFINITE("nonfinite: ", "how many floats of the image are NaN or infinite");

    private final String prefix;
    private final String meaning;

    OutputLine(String prefix, String meaning) {
      this.prefix = prefix;
      this.meaning = meaning;
    }

    /** {@return the line's prefix, up to and including its space} */
    public String prefix() {
      return prefix;
    }

    /**
     * The value of this line in {@code output}, or "" when there is none.
     *
     * @param output weaver-render's stdout
     * @return the line's value
     */
    public String in(String output) {
      for (String l : output.split("\n"))
        if (l.startsWith(prefix)) return l.substring(prefix.length()).strip();
      return "";
    }
  }

  /**
   * The lines of {@code --window --control} (the live preview, {@link HarnessWindow}): commands the
   * caller writes on the harness's stdin, and events and acknowledgements the harness prints on
   * stdout, one per line, each a prefix and its arguments separated by single spaces (a file name
   * is the rest of the line). The harness reads commands between frames and never blocks on them;
   * the end of stdin is {@link #QUIT}.
   */
  public enum Control {
    /**
     * {@code load FILE}: FILE holds harness arguments, one per line (the options of the command
     * line, {@code --window} and {@code --control} aside); the harness frees its inputs, loads
     * these instead and redraws. The image size and the device stay those it started with.
     */
    LOAD("load ", true, "load FILE: replace every input with the arguments in FILE, one a line"),
    /** {@code capture FILE}: write the next presented picture, read back from the swapchain. */
    CAPTURE("capture ", true, "capture FILE: write the next presented swapchain image to FILE"),
    /** {@code quit}: close the window; the harness then writes --out and exits as usual. */
    QUIT("quit", true, "close the window and exit as without --control"),
    /** {@code loaded ARGS}: the inputs of ARGS (a load's FILE, or command-line) are presented. */
    LOADED("loaded ", false, "loaded FILE|command-line: a picture of these inputs is presented"),
    /**
     * {@code captured FILE ENCODING}: FILE is an image file of the presented picture as displayed:
     * each channel the swapchain's 8-bit value over 255; ENCODING {@code srgb} (the sRGB transfer
     * function applied, as {@code render}'s PNG) or {@code linear}.
     */
    CAPTURED("captured ", false, "captured FILE srgb|linear: FILE holds the presented picture"),
    /** {@code orbit DX DY}: the cursor moved DX, DY pixels with the left button held. */
    ORBIT("orbit ", false, "orbit DX DY: dragged DX, DY pixels with the left button"),
    /** {@code zoom STEPS}: the scroll wheel turned STEPS (positive: away from the user). */
    ZOOM("zoom ", false, "zoom STEPS: the scroll wheel turned STEPS"),
    /** {@code key NAME}: a key was pressed; NAME is A to Z, 0 to 9, SPACE or ESCAPE. */
    KEY("key ", false, "key NAME: a key was pressed (A-Z, 0-9, SPACE, ESCAPE)");

    /** The longest command line the harness reads, newline included. */
    public static final int LINE_MAX = 4096;

    /** The longest arguments file {@link #LOAD} reads, and the most arguments in it. */
    public static final int ARGS_FILE_MAX = 1 << 20;

    /** The most arguments an arguments file {@link #LOAD} reads holds. */
    public static final int ARGS_MAX = 256;

    private final String prefix;
    private final boolean command;
    private final String meaning;

    Control(String prefix, boolean command, String meaning) {
      this.prefix = prefix;
      this.command = command;
      this.meaning = meaning;
    }

    /** {@return the line's prefix, with its trailing space when arguments follow} */
    public String prefix() {
      return prefix;
    }

    /**
     * A command (stdin) rather than an event (stdout).
     *
     * @return whether the harness reads this line
     */
    public boolean command() {
      return command;
    }

    /**
     * The line with these arguments: {@code load} and {@code /tmp/a} make {@code load /tmp/a}.
     *
     * @param arguments the words after the prefix
     * @return the line, without its newline
     */
    public String line(String... arguments) {
      return prefix + String.join(" ", arguments);
    }

    /**
     * This line's arguments after the prefix.
     *
     * @param line a line the harness printed or read
     * @return the text after the prefix, or null when {@code line} is no such line
     */
    public String argumentsOf(String line) {
      if (prefix.endsWith(" "))
        return line.startsWith(prefix) ? line.substring(prefix.length()) : null;
      return line.equals(prefix) ? "" : null;
    }
  }

  /** weaver-render's exit codes. */
  public enum ExitCode {
    /** Rendered and wrote the image. */
    OK(0, "ok"),
    /** An input file was malformed. */
    INPUT(1, "bad input"),
    /** The command line was wrong. */
    USAGE(2, "bad usage"),
    /** A Vulkan call failed. */
    VULKAN(3, "Vulkan failure"),
    /** A required Vulkan layer or driver is missing. */
    MISSING(4, "missing layer/driver"),
    /** The validation layers reported a message, which fails the render. */
    VALIDATION(5, "validation messages");

    private final int code;
    private final String meaning;

    ExitCode(int code, String meaning) {
      this.code = code;
      this.meaning = meaning;
    }

    /** {@return the process exit code} */
    public int code() {
      return code;
    }

    /** {@return what the code means, for the generated files' comments} */
    public String meaning() {
      return meaning;
    }
  }

  // ---------------------------------------------------------------------------------- generated

  private static final String GENERATED =
      "GENERATED from render-tests/src/main/java/org/"
          + "shadeweaver/render/HarnessInterface.java: do not edit.";

  /**
   * The C header the harness includes ({@link #HEADER}).
   *
   * @return the header's text
   */
  public static String cHeader() {
    StringBuilder h = new StringBuilder();
    h.append(
        """
        /* The harness interface: the vertex layout, the descriptor bindings, the
         * file headers, the timings file, the stdout lines and the exit codes that
         * weaver-render shares with the Java side (org.shadeweaver.render) and the
         * Python scripts (which read ../harness_interface.json). Every number in
         * the files is little endian.
         *
        """);
    h.append(" * ").append(GENERATED).append("\n");
    h.append(" * Change the description there and regenerate with\n");
    h.append(" *   ").append(REGENERATE).append("\n");
    h.append(" * (HarnessInterfaceTest fails while this file is stale). */\n");
    h.append("#ifndef WEAVER_HARNESS_INTERFACE_H\n#define WEAVER_HARNESS_INTERFACE_H\n\n");

    section(h, "vertex layout");
    h.append("/* One interleaved vertex buffer of floats, by location:\n");
    for (Attribute a : Attribute.values()) {
      h.append(
          String.format(
              Locale.ROOT,
              " *   %d %-10s %s bytes %2d-%2d  %s\n",
              a.location(),
              a.global(),
              a.glslType(),
              a.byteOffset(),
              a.byteOffset() + a.components() * FLOAT_BYTES - 1,
              a.meaning()));
    }
    h.setLength(h.length() - 1);
    h.append(" */\n");
    define(h, "VERTEX_FLOATS", VERTEX_FLOATS);
    define(h, "VERTEX_STRIDE", VERTEX_STRIDE, "bytes");
    define(h, "VERTEX_ATTRIBUTES", Attribute.values().length);
    List<String> offsets = new ArrayList<>();
    List<String> formats = new ArrayList<>();
    for (Attribute a : Attribute.values()) {
      offsets.add(Integer.toString(a.byteOffset()));
      formats.add(a.vulkanFormat());
    }
    h.append("/* By location; the formats need <vulkan/vulkan.h>. */\n");
    h.append("#define VERTEX_ATTRIBUTE_OFFSETS {").append(String.join(", ", offsets)).append("}\n");
    h.append("#define VERTEX_ATTRIBUTE_FORMATS \\\n    {")
        .append(String.join(", ", formats))
        .append("}\n");
    define(h, "INDEX_BYTES", INDEX_BYTES, "u32, a triangle list");
    h.append('\n');

    section(h, "bindings");
    define(h, "DESCRIPTOR_SET", DESCRIPTOR_SET, "of every resource");
    define(h, "VS_UNIFORMS_BINDING", VERTEX_UNIFORMS_BINDING, "--vs-uniforms");
    define(h, "FS_UNIFORMS_BINDING", FRAGMENT_UNIFORMS_BINDING, "--fs-uniforms");
    define(
        h,
        "FIRST_SAMPLER_BINDING",
        FIRST_SAMPLER_BINDING,
        "the weaver's samplers; any free binding works");
    define(
        h,
        "SHADOW_UNIFORMS_BINDING",
        SHADOW_UNIFORMS_BINDING,
        "--shadow-uniforms, in the shadow pass's set");
    h.append('\n');

    section(h, "files");
    for (Header f : headers()) {
      String p = f.key().toUpperCase(Locale.ROOT);
      h.append("/* ").append(f.key()).append(": \"").append(f.magicText()).append('"');
      for (String field : f.fields()) h.append(", u32 ").append(field);
      h.append(";\n * then ").append(f.payload()).append(". */\n");
      h.append("#define ").append(p).append("_MAGIC ").append(cString(f.magic())).append('\n');
      define(h, p + "_MAGIC_BYTES", f.magic().length());
      h.append("#define ")
          .append(p)
          .append("_MAGIC_TEXT ")
          .append(cString('"' + f.magicText() + '"'))
          .append(" /* as messages quote it */\n");
      for (String field : f.fields())
        define(h, p + "_" + snake(field) + "_OFFSET", f.offset(field));
      define(h, p + "_HEADER_BYTES", f.headerBytes());
    }
    define(h, "TEXEL_BYTES", TEXEL_BYTES, "RGBA float: texture texels and image pixels");
    h.append("#define TEXEL_FORMAT ").append(TEXEL_FORMAT).append('\n');
    define(h, "TEXTURE_LAYERS_2D", TEXTURE_LAYERS_2D);
    define(h, "TEXTURE_LAYERS_CUBE", TEXTURE_LAYERS_CUBE, "+X, -X, +Y, -Y, +Z, -Z");
    h.append(
        "/* --vs-uniforms, --fs-uniforms, --shadow-uniforms: the std140 block's bytes, no"
            + " header. */\n");
    h.append('\n');

    section(h, "timings file");
    String number = "%." + TIMINGS.decimals() + "f";
    String frame =
        TIMINGS.frame() + " %u " + TIMINGS.cpu() + " " + number + " " + TIMINGS.gpu() + " ";
    h.append("#define TIMINGS_FRAME_LINE ").append(cString(frame + number + "\n")).append('\n');
    h.append("#define TIMINGS_FRAME_LINE_NO_GPU ")
        .append(cString(frame + TIMINGS.noGpu() + "\n"))
        .append('\n');
    h.append("#define TIMINGS_MEDIAN_LINE ")
        .append(cString(TIMINGS.medianPrefix() + number + "\n"))
        .append('\n');
    h.append('\n');

    section(h, "stdout lines");
    for (OutputLine l : OutputLine.values()) {
      h.append("#define OUTPUT_")
          .append(l.name())
          .append(' ')
          .append(cString(l.prefix()))
          .append(" /* ")
          .append(l.meaning)
          .append(" */\n");
    }
    h.append('\n');

    section(h, "--control lines");
    h.append("/* --window --control: commands on stdin, events on stdout, one a line. */\n");
    for (Control c : Control.values()) {
      h.append("#define CONTROL_")
          .append(c.name())
          .append(' ')
          .append(cString(c.prefix()))
          .append(" /* ")
          .append(c.command() ? "stdin: " : "stdout: ")
          .append(c.meaning)
          .append(" */\n");
    }
    define(h, "CONTROL_LINE_MAX", Control.LINE_MAX, "bytes of one command, newline included");
    define(h, "CONTROL_ARGS_FILE_MAX", Control.ARGS_FILE_MAX, "bytes of a load FILE");
    define(h, "CONTROL_ARGS_MAX", Control.ARGS_MAX, "arguments in a load FILE");
    h.append('\n');

    section(h, "exit codes");
    h.append("enum {\n");
    for (ExitCode e : ExitCode.values()) {
      h.append("    EXIT_")
          .append(e.name())
          .append(" = ")
          .append(e.code())
          .append(", /* ")
          .append(e.meaning())
          .append(" */\n");
    }
    h.append("};\n");
    h.append("/* The usage text's list of them. */\n#define EXIT_CODES_TEXT");
    for (String line : exitCodesText()) h.append(" \\\n    ").append(cString(line + "\n"));
    h.append("\n\n#endif\n");
    return h.toString();
  }

  /** The usage text's lines listing the exit codes, wrapped at 90 columns. */
  static List<String> exitCodesText() {
    String first = "exit codes: ";
    List<String> lines = new ArrayList<>();
    StringBuilder line = new StringBuilder(first);
    ExitCode[] codes = ExitCode.values();
    for (int i = 0; i < codes.length; i++) {
      String item = codes[i].code() + " " + codes[i].meaning() + (i + 1 < codes.length ? "," : "");
      if (line.length() > first.length() && line.length() + 1 + item.length() > 90) {
        lines.add(line.toString());
        line = new StringBuilder(" ".repeat(first.length()));
      } else if (line.length() > first.length()) {
        line.append(' ');
      }
      line.append(item);
    }
    lines.add(line.toString());
    return lines;
  }

  private static void section(StringBuilder h, String name) {
    h.append("/* ")
        .append("-".repeat(Math.max(3, 70 - name.length())))
        .append(' ')
        .append(name)
        .append(" */\n");
  }

  private static void define(StringBuilder h, String name, int value) {
    h.append("#define ").append(name).append(' ').append(value).append('\n');
  }

  private static void define(StringBuilder h, String name, int value, String comment) {
    h.append("#define ")
        .append(name)
        .append(' ')
        .append(value)
        .append(" /* ")
        .append(comment)
        .append(" */\n");
  }

  /** vertexCount to VERTEX_COUNT. */
  private static String snake(String camel) {
    return camel.replaceAll("([a-z])([A-Z])", "$1_$2").toUpperCase(Locale.ROOT);
  }

  /** A C string literal of {@code s} (printable ASCII, NUL, newline). */
  static String cString(String s) {
    StringBuilder b = new StringBuilder("\"");
    for (int i = 0; i < s.length(); i++) {
      char c = s.charAt(i);
      boolean octalNext = i + 1 < s.length() && s.charAt(i + 1) >= '0' && s.charAt(i + 1) <= '7';
      switch (c) {
        case '\0' -> b.append(octalNext ? "\\000" : "\\0");
        case '\n' -> b.append("\\n");
        case '"' -> b.append("\\\"");
        case '\\' -> b.append("\\\\");
        default -> {
          if (c < 0x20 || c > 0x7e) throw new IllegalArgumentException("not printable: " + s);
          b.append(c);
        }
      }
    }
    return b.append('"').toString();
  }

  /**
   * The JSON the Python scripts read ({@link #JSON}), through Jackson ({@link JsonLines}): one
   * entry a line, as the scripts' readers have always seen it.
   *
   * @return the JSON text
   */
  public static String json() {
    StringBuilder j = new StringBuilder("{\n");
    j.append("  ").append(field("generated", GENERATED + " Regenerate with: " + REGENERATE));
    j.append(",\n  ").append(field("byte_order", "little"));
    j.append(",\n  \"vertex\": {\n");
    j.append("    ").append(field("floats", VERTEX_FLOATS)).append(",\n");
    j.append("    ").append(field("stride", VERTEX_STRIDE)).append(",\n");
    j.append("    ").append(field("index_bytes", INDEX_BYTES)).append(",\n");
    j.append("    \"attributes\": [\n");
    Attribute[] attributes = Attribute.values();
    for (int i = 0; i < attributes.length; i++) {
      Attribute a = attributes[i];
      ObjectNode o = JsonLines.object();
      o.put("name", a.key());
      o.put("global", a.global());
      o.put("location", a.location());
      o.put("components", a.components());
      o.put("offset", a.byteOffset());
      o.put("glsl_type", a.glslType());
      o.put("format", a.vulkanFormat());
      j.append("      ").append(inline(o)).append(i + 1 < attributes.length ? ",\n" : "\n");
    }
    j.append("    ]\n  },\n");
    ObjectNode bindings = JsonLines.object();
    bindings.put("descriptor_set", DESCRIPTOR_SET);
    bindings.put("vertex_uniforms", VERTEX_UNIFORMS_BINDING);
    bindings.put("fragment_uniforms", FRAGMENT_UNIFORMS_BINDING);
    bindings.put("first_sampler", FIRST_SAMPLER_BINDING);
    bindings.put("shadow_uniforms", SHADOW_UNIFORMS_BINDING);
    j.append("  ").append(field("bindings", bindings)).append(",\n");
    j.append("  \"files\": {\n");
    for (Header f : headers()) {
      // The entry breaks before "payload": its first line the header, its second the payload.
      ObjectNode head = JsonLines.object();
      head.put("magic", f.magic());
      head.put("header_bytes", f.headerBytes());
      ArrayNode fields = head.putArray("fields");
      for (String field : f.fields())
        fields.addObject().put("name", field).put("offset", f.offset(field));
      ObjectNode rest = JsonLines.object();
      rest.put("payload", f.payload());
      if (f == MESH) {
        rest.put("vertex_bytes", VERTEX_STRIDE);
        rest.put("index_bytes", INDEX_BYTES);
      } else if (f == TEXTURE) {
        rest.put("texel_bytes", TEXEL_BYTES);
        rest.put("layers_2d", TEXTURE_LAYERS_2D);
        rest.put("layers_cube", TEXTURE_LAYERS_CUBE);
      } else {
        rest.put("pixel_bytes", TEXEL_BYTES);
      }
      String first = inline(head);
      String second = inline(rest);
      j.append("    ")
          .append(inline(f.key()))
          .append(": ")
          .append(first, 0, first.length() - 1)
          .append(",\n      ")
          .append(second, 1, second.length())
          .append(",\n");
    }
    ObjectNode uniforms = JsonLines.object();
    uniforms.putNull("magic");
    uniforms.put("header_bytes", 0);
    uniforms.put("payload", "the std140 uniform block's bytes");
    j.append("    ").append(field("uniforms", uniforms)).append(",\n");
    ObjectNode timings = JsonLines.object();
    timings.put("frame", TIMINGS.frame());
    timings.put("cpu", TIMINGS.cpu());
    timings.put("gpu", TIMINGS.gpu());
    timings.put("no_gpu", TIMINGS.noGpu());
    timings.put("median", TIMINGS.median());
    timings.put("decimals", TIMINGS.decimals());
    j.append("    ").append(field("timings", timings)).append("\n");
    j.append("  },\n");
    ObjectNode lines = JsonLines.object();
    for (OutputLine l : OutputLine.values())
      lines.put(l.name().toLowerCase(Locale.ROOT), l.prefix());
    j.append("  ").append(field("output_lines", lines)).append(",\n");
    ObjectNode codes = JsonLines.object();
    for (ExitCode c : ExitCode.values()) codes.put(c.name().toLowerCase(Locale.ROOT), c.code());
    ObjectNode controls = JsonLines.object();
    for (Control c : Control.values()) controls.put(c.name().toLowerCase(Locale.ROOT), c.prefix());
    j.append("  ").append(field("control", controls)).append(",\n");
    j.append("  ").append(field("exit_codes", codes)).append("\n}\n");
    return j.toString();
  }

  /**
   * Each generated file (from the repository root) and what it must hold.
   *
   * @return the header and the JSON, with their content
   */
  public static List<Generated> generated() {
    return List.of(new Generated(HEADER, cHeader()), new Generated(JSON, json()));
  }

  /**
   * A generated file and its content.
   *
   * @param file the file's path from the repository root
   * @param content what it must hold
   */
  public record Generated(Path file, String content) {
    /**
     * Null when {@code file} under {@code root} holds the content, else a diff to make it so.
     *
     * @param root the repository root
     * @return the diff, or null when the file is current
     * @throws IOException when the file cannot be read
     */
    public String staleness(Path root) throws IOException {
      Path f = root.resolve(file);
      String current = Files.exists(f) ? Files.readString(f, StandardCharsets.UTF_8) : "";
      return current.equals(content) ? null : diff(file.toString(), current, content);
    }

    /**
     * Writes the content to {@code file} under {@code root}.
     *
     * @param root the repository root
     * @throws IOException when the file cannot be written
     */
    public void write(Path root) throws IOException {
      Files.writeString(root.resolve(file), content, StandardCharsets.UTF_8);
    }
  }

  /**
   * A line diff from {@code was} to {@code want} ({@code -} lines to remove, {@code +} lines to
   * add, two lines of context), by the longest common subsequence.
   */
  static String diff(String name, String was, String want) {
    String[] a = was.split("\n", -1);
    String[] b = want.split("\n", -1);
    int[][] lcs = new int[a.length + 1][b.length + 1];
    for (int i = a.length - 1; i >= 0; i--) {
      for (int k = b.length - 1; k >= 0; k--) {
        lcs[i][k] =
            a[i].equals(b[k]) ? lcs[i + 1][k + 1] + 1 : Math.max(lcs[i + 1][k], lcs[i][k + 1]);
      }
    }
    List<String> ops = new ArrayList<>();
    int i = 0;
    int k = 0;
    while (i < a.length || k < b.length) {
      if (i < a.length && k < b.length && a[i].equals(b[k])) {
        ops.add("  " + a[i++]);
        k++;
      } else if (i < a.length && (k == b.length || lcs[i + 1][k] >= lcs[i][k + 1])) {
        ops.add("- " + a[i++]);
      } else {
        ops.add("+ " + b[k++]);
      }
    }
    StringBuilder out =
        new StringBuilder("--- " + name + " (checked in)\n+++ " + name + " (generated)\n");
    int lastShown = -1;
    for (int n = 0; n < ops.size(); n++) {
      boolean near = false;
      for (int d = -2; d <= 2 && !near; d++) {
        int m = n + d;
        near = m >= 0 && m < ops.size() && !ops.get(m).startsWith("  ");
      }
      if (!near) continue;
      if (lastShown >= 0 && n > lastShown + 1) out.append("...\n");
      out.append(ops.get(n)).append('\n');
      lastShown = n;
    }
    return out.toString();
  }

  /**
   * {@code --write [ROOT]} rewrites the generated files under the repository root (default: the
   * working directory); {@code --check [ROOT]} prints a diff and exits 1 when either is stale.
   *
   * @param args {@code --write} or {@code --check}, then the repository root
   * @throws IOException when a generated file cannot be read or written
   */
  public static void main(String[] args) throws IOException {
    if (args.length < 1 || args.length > 2 || !Set.of("--write", "--check").contains(args[0])) {
      System.err.println("usage: HarnessInterface --write|--check [REPOSITORY_ROOT]");
      System.exit(2);
    }
    Path root = Path.of(args.length == 2 ? args[1] : "");
    boolean stale = false;
    for (Generated g : generated()) {
      if (args[0].equals("--write")) {
        g.write(root);
        System.out.println("wrote " + root.resolve(g.file()));
      } else {
        String diff = g.staleness(root);
        if (diff != null) {
          System.out.print(diff);
          stale = true;
        }
      }
    }
    if (stale) System.exit(1);
  }
}
