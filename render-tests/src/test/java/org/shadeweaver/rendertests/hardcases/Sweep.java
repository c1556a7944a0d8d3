package org.shadeweaver.rendertests.hardcases;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.render.HarnessInterface;
import org.shadeweaver.render.HarnessInterface.Attribute;
import org.shadeweaver.render.Mesh;
import org.shadeweaver.render.RenderJob;
import org.shadeweaver.render.RenderedImage;
import org.shadeweaver.render.Texture;
import org.shadeweaver.render.WeaverRender;
import org.shadeweaver.validate.GlslangValidator;

/**
 * The full-screen sweep harness of the numerical hard cases: a hand-written GLSL 450 vertex shader
 * draws a full-screen quad, and a fragment shader evaluates the library's atom bodies (taken from
 * the atom files through {@link AtomLibrary}, each wrapped in a function) at inputs read with
 * {@code texelFetch} from float textures, one texel per pixel. The inputs are computed once in Java
 * as floats, so the GPU and the double-precision Java reference see the same bits. The image is
 * twice as wide as the input grid: the left half runs the guarded (library) code, the right half
 * the unguarded (naive) code, at the same inputs.
 */
final class Sweep {
  static final AtomLibrary LIBRARY = AtomLibrary.standard().library();

  static final String VERTEX =
      """
      #version 450
      layout(location = %d) in %s position;
      void main(void) {
        gl_Position = vec4(position, 1.0);
      }
      """
          .formatted(Attribute.POSITION.location(), Attribute.POSITION.glslType());

  private Sweep() {}

  /**
   * The body of atom {@code name} as a function {@code void atom_NAME(...)}: its params ({@code
   * in}, declaration order), then the globals its body reads ({@code in}, declaration order), then
   * its returns ({@code out}).
   */
  static String function(String name) {
    Atom a = LIBRARY.atom(name);
    if (a == null) throw new IllegalArgumentException("no atom " + name);
    List<String> args = new ArrayList<>();
    Set<String> ports = new LinkedHashSet<>();
    for (Port p : a.params()) {
      args.add("in " + p.type().storage() + " " + p.name());
      ports.add(p.name());
    }
    for (Global g : a.globals()) {
      if (!ports.contains(g.name()) && a.identifiers().contains(g.name())) {
        args.add("in " + g.type().storage() + " " + g.name());
      }
    }
    for (Port p : a.returns()) args.add("out " + p.type().storage() + " " + p.name());
    return "// atom "
        + name
        + " ("
        + a.position()
        + "), body verbatim\nvoid "
        + functionName(name)
        + "("
        + String.join(", ", args)
        + ") {\n"
        + a.body()
        + (a.body().endsWith("\n") ? "" : "\n")
        + "}\n";
  }

  static String functionName(String atom) {
    StringBuilder b = new StringBuilder("atom_");
    for (char c : atom.toCharArray()) b.append(Character.isLetterOrDigit(c) ? c : '_');
    return b.toString();
  }

  /** The fragment shader of a case; variant 0 both halves, 1 only guarded, 2 only unguarded. */
  static String fragment(SweepCase c, int variant) {
    StringBuilder s = new StringBuilder("#version 450\n");
    s.append("#define texture2D texture\n#define textureCube texture\n");
    s.append("#define VARIANT ").append(variant).append('\n');
    for (int i = 0; i < c.inputVectors(); i++) {
      s.append("layout(set = ")
          .append(HarnessInterface.DESCRIPTOR_SET)
          .append(", binding = ")
          .append(HarnessInterface.FIRST_SAMPLER_BINDING + i)
          .append(") uniform sampler2D inputTex")
          .append(i)
          .append(";\n");
    }
    for (SweepCase.Sampler t : c.samplers()) {
      s.append("layout(set = ")
          .append(HarnessInterface.DESCRIPTOR_SET)
          .append(", binding = ")
          .append(t.binding())
          .append(") uniform ")
          .append(t.texture().isCube() ? "samplerCube " : "sampler2D ")
          .append(t.name())
          .append(";\n");
    }
    s.append("layout(location = 0) out vec4 fragColor;\n\n");
    Set<String> routines = new LinkedHashSet<>();
    for (String atom : c.atoms()) routines.addAll(LIBRARY.atom(atom).routines());
    for (String r : routines) s.append(LIBRARY.routine(r).body()).append('\n');
    for (String atom : c.atoms()) s.append(function(atom)).append('\n');
    if (!c.naive().isBlank())
      s.append("// unguarded (naive) code\n").append(c.naive()).append('\n');
    s.append("void main(void) {\n");
    s.append("    ivec2 px = ivec2(gl_FragCoord.xy);\n");
    s.append("    ivec2 ip = ivec2(px.x % ").append(c.width()).append(", px.y);\n");
    for (int i = 0; i < 4; i++) {
      s.append("    vec4 in")
          .append(i)
          .append(" = ")
          .append(i < c.inputVectors() ? "texelFetch(inputTex" + i + ", ip, 0)" : "vec4(0.0)")
          .append(";\n");
    }
    s.append("    vec4 result = vec4(0.0);\n");
    s.append("#if VARIANT == 0\n    if (px.x < ")
        .append(c.width())
        .append(") {\n")
        .append(indent(c.guarded()))
        .append("    } else {\n")
        .append(indent(c.unguarded()))
        .append("    }\n#elif VARIANT == 1\n    {\n")
        .append(indent(c.guarded()))
        .append("    }\n#else\n    {\n")
        .append(indent(c.unguarded()))
        .append("    }\n#endif\n");
    s.append("    fragColor = result;\n}\n");
    return s.toString();
  }

  private static String indent(String code) {
    StringBuilder b = new StringBuilder();
    for (String l : code.strip().split("\n")) b.append("        ").append(l).append('\n');
    return b.toString();
  }

  /** What one sweep rendered: the float image and the inputs it read. */
  record Rendered(RenderedImage image, float[][] inputs, String fragmentSource) {}

  static Rendered render(SweepCase c, Path work) throws IOException {
    Files.createDirectories(work);
    int w = c.width();
    int h = c.height();
    float[][] inputs = new float[w * h][];
    for (int y = 0; y < h; y++) {
      for (int x = 0; x < w; x++) {
        float[] in = c.inputs().at(x, y);
        float[] padded = new float[16];
        System.arraycopy(in, 0, padded, 0, Math.min(16, in.length));
        inputs[y * w + x] = padded;
      }
    }
    List<String> args = new ArrayList<>();
    for (int i = 0; i < c.inputVectors(); i++) {
      float[] texels = new float[w * h * 4];
      for (int p = 0; p < w * h; p++) System.arraycopy(inputs[p], i * 4, texels, p * 4, 4);
      Path file = work.resolve("input" + i + ".tex");
      new Texture(w, h, 1, texels).write(file);
      args.addAll(
          List.of("--texture", (HarnessInterface.FIRST_SAMPLER_BINDING + i) + ":2d:" + file));
    }
    for (SweepCase.Sampler t : c.samplers()) {
      Path file = work.resolve("tex-" + t.name() + ".tex");
      t.texture().write(file);
      args.addAll(
          List.of(
              "--texture",
              t.binding() + ":" + (t.texture().isCube() ? "cube" : "2d") + ":" + file));
    }
    String frag = fragment(c, 0);
    Files.writeString(work.resolve("sweep.frag"), frag);
    Path vs = compile(VERTEX, "vert", work.resolve("sweep.vert.spv"));
    Path fs = compile(frag, "frag", work.resolve("sweep.frag.spv"));
    Path mesh = work.resolve("quad.bin");
    writeQuad(mesh);
    Path out = work.resolve("sweep.img");
    List<String> all =
        new ArrayList<>(
            List.of(
                "--vert",
                vs.toString(),
                "--frag",
                fs.toString(),
                "--mesh",
                mesh.toString(),
                "--out",
                out.toString(),
                "--width",
                Integer.toString(2 * w),
                "--height",
                Integer.toString(h),
                "--clear",
                "0,0,0,0",
                "--validation"));
    all.addAll(args);
    WeaverRender.Result r = new WeaverRender(RenderJob.defaultHarness()).run(all, 120);
    if (!r.ok()) {
      throw new IOException(
          "weaver-render failed (exit "
              + r.exitCode()
              + ") for "
              + c.id()
              + ":\n"
              + r.output()
              + "\n"
              + frag);
    }
    return new Rendered(RenderedImage.read(out), inputs, frag);
  }

  static Path compile(String glsl, String stage, Path out) throws IOException {
    GlslangValidator.Result r =
        new GlslangValidator().validate(glsl, List.of("-V", "-S", stage), true);
    if (!r.accepted() || r.spirv() == null) {
      throw new IOException(
          "glslang rejected the " + stage + " shader:\n" + r.output() + "\n" + numbered(glsl));
    }
    Files.write(out, r.spirv());
    return out;
  }

  private static String numbered(String s) {
    StringBuilder b = new StringBuilder();
    String[] lines = s.split("\n");
    for (int i = 0; i < lines.length; i++)
      b.append(i + 1).append(": ").append(lines[i]).append('\n');
    return b.toString();
  }

  /** Two triangles covering clip space, as a harness mesh. */
  static void writeQuad(Path file) throws IOException {
    float[][] p = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    float[] v = new float[p.length * Mesh.STRIDE];
    for (int i = 0; i < p.length; i++) {
      put(v, i, Attribute.POSITION, p[i][0], p[i][1], 0); // clip space
      put(v, i, Attribute.NORMAL, 0, 0, 1);
      put(v, i, Attribute.TANGENT, 1, 0, 0, 1);
      put(v, i, Attribute.TEXCOORD, 0, 0);
    }
    new Mesh(v, new int[] {0, 1, 2, 0, 2, 3}).write(file);
  }

  private static void put(float[] vertices, int vertex, Attribute a, float... values) {
    if (values.length != a.components())
      throw new IllegalArgumentException(a + ": " + values.length);
    System.arraycopy(values, 0, vertices, vertex * Mesh.STRIDE + a.offset(), values.length);
  }

  /**
   * The guard's cost: each variant's fragment shader alone compiled with glslang, optimized with
   * {@code spirv-opt -O}, and its instructions inside function bodies counted (labels, function and
   * parameter declarations left out). Returns {guarded, unguarded}, or null without spirv-opt.
   */
  static int[] cost(SweepCase c, Path work) throws IOException {
    int[] out = new int[2];
    for (int v = 1; v <= 2; v++) {
      Path spv = compile(fragment(c, v), "frag", work.resolve("cost" + v + ".spv"));
      Path opt = work.resolve("cost" + v + ".opt.spv");
      if (!spirvOpt(spv, opt)) return null;
      out[v - 1] = countInstructions(Files.readAllBytes(opt));
    }
    return out;
  }

  static boolean spirvOpt(Path in, Path out) throws IOException {
    String exe = System.getenv().getOrDefault("SPIRV_OPT", "spirv-opt");
    ProcessBuilder pb =
        new ProcessBuilder(exe, "-O", in.toString(), "-o", out.toString())
            .redirectErrorStream(true)
            .redirectOutput(ProcessBuilder.Redirect.DISCARD);
    try {
      Process p = pb.start();
      if (!p.waitFor(60, TimeUnit.SECONDS)) {
        p.destroyForcibly();
        return false;
      }
      return p.exitValue() == 0;
    } catch (IOException e) {
      return false;
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      return false;
    }
  }

  /**
   * Instructions inside functions, without OpFunction, OpFunctionParameter, OpLabel, OpFunctionEnd.
   */
  static int countInstructions(byte[] spirv) {
    ByteBuffer b = ByteBuffer.wrap(spirv).order(ByteOrder.LITTLE_ENDIAN);
    int words = spirv.length / 4;
    int i = 5;
    int count = 0;
    boolean inFunction = false;
    while (i < words) {
      int w = b.getInt(i * 4);
      int n = w >>> 16;
      int op = w & 0xffff;
      if (n == 0) break;
      if (op == 54) inFunction = true;
      else if (op == 56) inFunction = false;
      else if (inFunction && op != 55 && op != 248) count++;
      i += n;
    }
    return count;
  }
}
