package org.shadeweaver.render;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.shadeweaver.emit.ShaderInterface;
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.validate.GlslangValidator;

/**
 * The files the harness {@code weaver-render} needs for one scene and one pair of woven shaders,
 * written into a work folder, and the harness arguments that name them. The one entry point is
 * {@link #prepare}; the caller compiles the two shaders to SPIR-V and passes their paths to {@link
 * #arguments}.
 *
 * <p>Written ({@link HarnessInterface} has the formats and bindings): {@code mesh.bin} (WVMESH1);
 * {@code vs.bin} and {@code fs.bin}, each stage's std140 uniform block (only for a stage with
 * uniforms; binding 0 and 1); one {@code tex-B-NAME.tex} (WVTEX1) per sampler binding B of either
 * stage; and with a {@code shadow} statement whose sampler a shader reads, {@code shadow.vert.spv}
 * (compiled from {@link #SHADOW_VERTEX_GLSL} with glslangValidator) and {@code shadow.bin} (its
 * block: {@code matLightO2C}). A sampler the scene does not give is bound to a 1x1 texture, a flat
 * normal (0.5, 0.5, 1, 1) when its name contains "normal", else white, with a warning.
 */
public final class RenderInputs {
  /** The depth-only vertex shader of the shadow pre-pass: the mesh seen by the projector. */
  public static final String SHADOW_VERTEX_GLSL =
      """
      #version 450
      layout(std140, set = %d, binding = %d) uniform ShadowBlock {
        mat4 matLightO2C;
      };
      layout(location = %d) in %s position;
      void main(void) {
        gl_Position = matLightO2C * vec4(position, 1.0);
      }
      """
          .formatted(
              HarnessInterface.DESCRIPTOR_SET,
              HarnessInterface.SHADOW_UNIFORMS_BINDING,
              HarnessInterface.Attribute.POSITION.location(),
              HarnessInterface.Attribute.POSITION.glslType());

  /**
   * One texture the harness binds.
   *
   * @param binding the descriptor binding
   * @param cube whether it is a cube map
   * @param file the texture file
   */
  public record BoundTexture(int binding, boolean cube, Path file) {}

  private final Scene scene;
  private final Path mesh;
  private final Path vertexUniforms;
  private final Path fragmentUniforms;
  private final List<BoundTexture> textures;
  private final Path shadowVertex;
  private final Path shadowUniforms;
  private final int shadowBinding;

  private RenderInputs(
      Scene scene,
      Path mesh,
      Path vertexUniforms,
      Path fragmentUniforms,
      List<BoundTexture> textures,
      Path shadowVertex,
      Path shadowUniforms,
      int shadowBinding) {
    this.scene = scene;
    this.mesh = mesh;
    this.vertexUniforms = vertexUniforms;
    this.fragmentUniforms = fragmentUniforms;
    this.textures = List.copyOf(textures);
    this.shadowVertex = shadowVertex;
    this.shadowUniforms = shadowUniforms;
    this.shadowBinding = shadowBinding;
  }

  /**
   * Computes and writes everything scene-specific for the two stages' interfaces (either may be
   * null for a stage without an interface). Binding problems are reported to {@code diagnostics}
   * (errors: a scene value of the wrong size or kind, an unreadable PNG, a file that cannot be
   * written; warnings: defaults and unused scene entries). Returns null after an error.
   *
   * <p>The steps: pack each stage's uniform block; bind every sampler to a texture or the shadow
   * pre-pass; report unused scene entries; compile the shadow pre-pass when a sampler reads it;
   * write the files.
   *
   * @param scene the scene
   * @param vertex the vertex stage's interface, or null
   * @param fragment the fragment stage's interface, or null
   * @param workDir the folder to write the files to
   * @param diagnostics where binding problems are reported
   * @return the inputs, or null
   */
  public static RenderInputs prepare(
      Scene scene,
      ShaderInterface vertex,
      ShaderInterface fragment,
      Path workDir,
      Diagnostics diagnostics) {
    SceneBinder binder = new SceneBinder(scene, diagnostics);
    byte[] vs = vertex == null ? null : binder.pack(vertex);
    byte[] fs = fragment == null ? null : binder.pack(fragment);
    Samplers samplers = new Samplers(scene, binder, diagnostics);
    samplers.bindAll(vertex, fragment);
    binder.reportUnused();
    if (samplers.failed || binder.failed()) return null;
    ShadowPass shadow = null;
    if (samplers.shadowBinding >= 0) {
      shadow = ShadowPass.compile(scene, binder, diagnostics);
      if (shadow == null) return null;
    }
    try {
      Files.createDirectories(workDir);
      Path meshFile = workDir.resolve("mesh.bin");
      MeshBuilder.of(scene.mesh()).write(meshFile);
      Path vsFile = write(workDir.resolve("vs.bin"), vs);
      Path fsFile = write(workDir.resolve("fs.bin"), fs);
      List<BoundTexture> files = samplers.write(workDir);
      Path shadowVert =
          shadow == null ? null : write(workDir.resolve("shadow.vert.spv"), shadow.spirv());
      Path shadowBin = shadow == null ? null : write(workDir.resolve("shadow.bin"), shadow.block());
      return new RenderInputs(
          scene, meshFile, vsFile, fsFile, files, shadowVert, shadowBin, samplers.shadowBinding);
    } catch (IOException e) {
      diagnostics.error(
          DiagnosticCode.SCENE_WRITE_FAILED,
          new Position(workDir.toString(), 0, 0),
          "cannot write the render inputs: " + e.getMessage());
      return null;
    }
  }

  /**
   * The sampler step: each sampler binding of either stage (the first stage to declare a binding
   * names it) gets a texture the scene makes, a 1x1 placeholder, or the shadow pre-pass.
   */
  private static final class Samplers {
    private final Scene scene;
    private final SceneBinder binder;
    private final Diagnostics diagnostics;
    private final Map<Integer, ShaderVariable> byBinding = new LinkedHashMap<>();
    private final Map<String, Texture> built = new HashMap<>();
    private final Map<Integer, Texture> bound = new LinkedHashMap<>();
    private int shadowBinding = -1;
    private boolean failed;

    Samplers(Scene scene, SceneBinder binder, Diagnostics diagnostics) {
      this.scene = scene;
      this.binder = binder;
      this.diagnostics = diagnostics;
    }

    void bindAll(ShaderInterface... stages) {
      for (ShaderInterface stage : stages) {
        if (stage == null) continue;
        for (ShaderVariable v : stage.withRole(ShaderVariable.Role.SAMPLER)) {
          byBinding.putIfAbsent(v.binding(), v);
        }
      }
      for (ShaderVariable v : byBinding.values()) {
        if (scene.shadow() != null && scene.shadow().name().equals(v.name())) {
          bindShadow(v);
          continue;
        }
        Texture t = texture(v);
        if (t == null) {
          failed = true;
        } else {
          bound.put(v.binding(), t);
        }
      }
    }

    /** The sampler that reads the shadow pre-pass: a 2D sampler, marking the projector used. */
    private void bindShadow(ShaderVariable v) {
      binder.markUsed(v.name());
      binder.markProjectorUsed();
      if (isCube(v)) {
        binder.error(
            scene.shadow().position(),
            "'" + v.name() + "' is a samplerCube in the shader; a shadow map is 2D");
        failed = true;
      }
      shadowBinding = v.binding();
    }

    /** The scene's texture for {@code v}, or a placeholder when it gives none; null on error. */
    private Texture texture(ShaderVariable v) {
      Scene.TextureSpec spec = scene.textures().get(v.name());
      if (spec == null) return placeholder(v);
      binder.markUsed(v.name());
      if (spec.isCube() != isCube(v)) {
        binder.error(
            spec.position(),
            "'"
                + v.name()
                + "' is a "
                + v.glslType()
                + " in the shader, but texture kind '"
                + spec.kind().keyword()
                + "' makes a "
                + (spec.isCube() ? "cube map" : "2D texture"));
        return null;
      }
      return build(spec, scene, built, binder, diagnostics);
    }

    /**
     * A 1x1 texture for a sampler the scene gives nothing for (a flat normal when its name says
     * normal, else white), with a warning; null after an error when a uniform statement names it.
     */
    private Texture placeholder(ShaderVariable v) {
      if (scene.uniforms().containsKey(v.name())) {
        binder.markUsed(v.name());
        binder.error(
            scene.uniforms().get(v.name()).position(),
            "'"
                + v.name()
                + "' is a "
                + v.glslType()
                + " in the shader; give it with 'texture', not 'uniform'");
        return null;
      }
      boolean normal = v.name().toLowerCase(Locale.ROOT).contains("normal");
      diagnostics.warning(
          DiagnosticCode.SCENE_DEFAULTED,
          new Position(scene.path(), 0, 0),
          "sampler '"
              + v.name()
              + "' ("
              + v.glslType()
              + "): the scene gives no texture; using"
              + (normal ? " a flat normal" : " white"));
      return normal
          ? Texture.solid(isCube(v), 0.5, 0.5, 1, 1)
          : Texture.solid(isCube(v), 1, 1, 1, 1);
    }

    private static boolean isCube(ShaderVariable v) {
      return v.glslType().equals("samplerCube");
    }

    /** Writes one {@code tex-B-NAME.tex} per bound sampler. */
    List<BoundTexture> write(Path workDir) throws IOException {
      List<BoundTexture> files = new ArrayList<>();
      for (Map.Entry<Integer, Texture> e : bound.entrySet()) {
        String name = byBinding.get(e.getKey()).name();
        Path file = workDir.resolve("tex-" + e.getKey() + "-" + name + ".tex");
        e.getValue().write(file);
        files.add(new BoundTexture(e.getKey(), e.getValue().isCube(), file));
      }
      return files;
    }
  }

  /** The shadow pre-pass: its vertex shader as SPIR-V and its uniform block. */
  private record ShadowPass(byte[] spirv, byte[] block) {
    /** Compiles {@link #SHADOW_VERTEX_GLSL} and packs {@code matLightO2C}; null on error. */
    static ShadowPass compile(Scene scene, SceneBinder binder, Diagnostics diagnostics) {
      GlslangValidator.Result r =
          new GlslangValidator().validate(SHADOW_VERTEX_GLSL, List.of("-V", "-S", "vert"), true);
      if (!r.accepted()) {
        diagnostics.error(
            DiagnosticCode.SCENE_TOOL_MISSING,
            scene.shadow().position(),
            "cannot compile the shadow pre-pass vertex shader: " + r.output().strip());
        return null;
      }
      Mat4 light =
          scene.projector() == null
              ? Mat4.identity()
              : binder.projectorMatrix("C").times(scene.model().matrix());
      ByteBuffer block = ByteBuffer.allocate(64).order(ByteOrder.LITTLE_ENDIAN);
      Std140.put(block, 0, Std140.shape("mat4"), light.columnMajor());
      if (scene.projector() == null) {
        diagnostics.warning(
            DiagnosticCode.SCENE_DEFAULTED,
            scene.shadow().position(),
            "the shadow map needs a 'projector'; using the identity");
      }
      return new ShadowPass(r.spirv(), block.array());
    }
  }

  private static Texture build(
      Scene.TextureSpec spec,
      Scene scene,
      Map<String, Texture> built,
      SceneBinder binder,
      Diagnostics diagnostics) {
    Texture done = built.get(spec.name());
    if (done != null) return done;
    if (spec.kind().argument() == TextureKind.Argument.TEXTURE) {
      Scene.TextureSpec source = scene.textures().get(spec.argument());
      binder.markUsed(source.name());
      if (build(source, scene, built, binder, diagnostics) == null) return null;
    }
    Texture t = TextureGenerator.make(spec, built, scene.directory(), diagnostics);
    if (t != null) built.put(spec.name(), t);
    return t;
  }

  private static Path write(Path file, byte[] bytes) throws IOException {
    if (bytes == null) return null;
    Files.write(file, bytes);
    return file;
  }

  /**
   * The harness arguments (without the program name) for these inputs and the given shaders.
   *
   * @param vertexSpirv the vertex stage's SPIR-V file
   * @param fragmentSpirv the fragment stage's SPIR-V file
   * @param outImage where the harness writes the image
   * @return the arguments
   */
  public List<String> arguments(Path vertexSpirv, Path fragmentSpirv, Path outImage) {
    List<String> a =
        new ArrayList<>(
            List.of(
                "--vert",
                vertexSpirv.toString(),
                "--frag",
                fragmentSpirv.toString(),
                "--mesh",
                mesh.toString(),
                "--out",
                outImage.toString()));
    if (vertexUniforms != null) a.addAll(List.of("--vs-uniforms", vertexUniforms.toString()));
    if (fragmentUniforms != null) a.addAll(List.of("--fs-uniforms", fragmentUniforms.toString()));
    for (BoundTexture t : textures) {
      a.addAll(
          List.of("--texture", t.binding() + ":" + (t.cube() ? "cube" : "2d") + ":" + t.file()));
    }
    if (shadowVertex != null) {
      a.addAll(
          List.of(
              "--shadow-vert",
              shadowVertex.toString(),
              "--shadow-uniforms",
              shadowUniforms.toString(),
              "--shadow-size",
              Integer.toString(scene.shadow().size()),
              "--shadow-binding",
              Integer.toString(shadowBinding)));
    }
    a.addAll(
        List.of(
            "--width",
            Integer.toString(scene.width()),
            "--height",
            Integer.toString(scene.height())));
    double[] c = scene.background();
    a.addAll(
        List.of(
            "--clear",
            String.format(Locale.ROOT, "%s,%s,%s,%s", num(c[0]), num(c[1]), num(c[2]), num(c[3]))));
    return a;
  }

  private static String num(double d) {
    return d == Math.rint(d) ? Long.toString((long) d) : Double.toString(d);
  }

  /** {@return the mesh file} */
  public Path mesh() {
    return mesh;
  }

  /**
   * The vertex stage's uniform block file, or null when that stage has no uniforms.
   *
   * @return the file, or null
   */
  public Path vertexUniforms() {
    return vertexUniforms;
  }

  /**
   * The fragment stage's uniform block file, or null when that stage has no uniforms.
   *
   * @return the file, or null
   */
  public Path fragmentUniforms() {
    return fragmentUniforms;
  }

  /** {@return the textures the harness binds, each at its binding} */
  public List<BoundTexture> textures() {
    return textures;
  }
}
