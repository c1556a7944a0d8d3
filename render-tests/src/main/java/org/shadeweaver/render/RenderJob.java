package org.shadeweaver.render;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.function.UnaryOperator;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.space.SpaceModel;
import org.shadeweaver.validate.GlslangValidator;

/**
 * Renders a tree with a scene: weaves both stages for Vulkan with the transforms the scene (or the
 * options) declare unitary ({@link SceneSpaces}), compiles them with glslang, lets the scene
 * compute what the shaders' interfaces ask for, and runs the {@code weaver-render} harness on
 * lavapipe. Optionally renders a hand-written shader for comparison: a fragment shader alone, with
 * the woven vertex stage and the woven interface's inputs; or a hand-written pair, vertex and
 * fragment, with its own varyings and uniforms, bound by the scene by name and the atom library's
 * types ({@link HandWrittenStage}).
 */
public final class RenderJob {
  /**
   * Where the harness is, how big, how many frames (timed), whether under the validation layer, and
   * what the command line declares about spaces.
   *
   * @param width the image size, or 0 for the scene's
   * @param unitary transforms declared unitary instead of the scene's {@code unitary} statement, or
   *     null to take the scene's
   * @param weaving the weave options the command line gives (variants, coercion order, cost order),
   *     applied to every weave of the render
   * @param harness the {@code weaver-render} binary
   * @param height the image height, or 0 for the scene's
   * @param frames how many frames to render and time
   * @param validation whether to run under the Vulkan validation layer
   */
  public record Options(
      Path harness,
      int width,
      int height,
      int frames,
      boolean validation,
      Set<String> unitary,
      UnaryOperator<WeaveRequest> weaving) {
    /**
     * Copies the unitary transforms, in their order, and defaults the weave options to none.
     *
     * @param harness the {@code weaver-render} binary
     * @param width the image width, or 0 for the scene's
     * @param height the image height, or 0 for the scene's
     * @param frames how many frames to render and time
     * @param validation whether to run under the validation layer
     * @param unitary transforms declared unitary, or null for the scene's
     * @param weaving the weave options, or null for none
     */
    public Options {
      unitary = unitary == null ? null : Collections.unmodifiableSet(new LinkedHashSet<>(unitary));
      weaving = weaving == null ? UnaryOperator.identity() : weaving;
    }

    /**
     * The scene's unitary transforms and the default weave options.
     *
     * @param harness the {@code weaver-render} binary
     * @param width the image width, or 0 for the scene's
     * @param height the image height, or 0 for the scene's
     * @param frames how many frames to render and time
     * @param validation whether to run under the validation layer
     */
    public Options(Path harness, int width, int height, int frames, boolean validation) {
      this(harness, width, height, frames, validation, null, UnaryOperator.identity());
    }

    /**
     * These options with {@code codes} declared unitary instead of the scene's statement.
     *
     * @param codes transform codes such as {@code O2W}
     * @return the changed options
     */
    public Options withUnitary(Set<String> codes) {
      return new Options(harness, width, height, frames, validation, codes, weaving);
    }
  }

  /**
   * A hand-written shader to render beside the woven one.
   *
   * @param fragment the fragment shader
   * @param vertex its own vertex shader, or null to use the woven vertex stage and interface
   */
  public record Reference(Path fragment, Path vertex) {}

  /**
   * One rendered image with the device it ran on and its frame times.
   *
   * @param image the image read back
   * @param device the device and its driver and API versions, as the harness prints them
   * @param driver the driver's own description, or ""
   * @param frameMillis each frame's time in milliseconds
   * @param medianMillis the median frame time
   */
  public record Frame(
      RenderedImage image,
      String device,
      String driver,
      List<Double> frameMillis,
      double medianMillis) {}

  /**
   * The woven render, the reference's when one was given, and the weave (its shaders, interfaces
   * and the spaces chosen).
   *
   * @param woven the woven shader's render
   * @param reference the hand-written shader's render, or null
   * @param weave the weave both renders used
   */
  public record Outcome(Frame woven, Frame reference, WeaveResult weave) {}

  /**
   * The harness binary: {@code -Dweaver.render}, {@code $WEAVER_RENDER}, or the CMake build.
   *
   * @return the path of the harness
   */
  public static Path defaultHarness() {
    String p = System.getProperty("weaver.render", System.getenv("WEAVER_RENDER"));
    return Path.of(p != null ? p : "render-tests/harness/build/weaver-render");
  }

  private RenderJob() {}

  /**
   * {@link #render(Weaver, Path, Path, Reference, Options, Path, Diagnostics)} with a fragment
   * reference.
   *
   * @param weaver the weaver, with its atom library
   * @param tree the tree file
   * @param scenePath the scene file
   * @param reference a hand-written fragment shader, or null
   * @param options size, frames, validation and weave options
   * @param workDir the folder for the harness's inputs
   * @param diagnostics where every problem is reported
   * @return the renders, or null
   * @throws IOException when the work folder cannot be written or read
   */
  public static Outcome render(
      Weaver weaver,
      Path tree,
      Path scenePath,
      Path reference,
      Options options,
      Path workDir,
      Diagnostics diagnostics)
      throws IOException {
    return render(
        weaver,
        tree,
        scenePath,
        reference == null ? null : new Reference(reference, null),
        options,
        workDir,
        diagnostics);
  }

  /**
   * Renders {@code tree} with the scene, and {@code reference} when not null. Returns null after
   * reporting a problem (the scene, its unitary declarations, weaving, compiling, binding, the
   * harness).
   *
   * @param weaver the weaver, with its atom library
   * @param tree the tree file
   * @param scenePath the scene file
   * @param reference a hand-written shader or pair, or null
   * @param options size, frames, validation and weave options
   * @param workDir the folder for the harness's inputs
   * @param diagnostics where every problem is reported
   * @return the renders, or null
   * @throws IOException when the work folder cannot be written or read
   */
  public static Outcome render(
      Weaver weaver,
      Path tree,
      Path scenePath,
      Reference reference,
      Options options,
      Path workDir,
      Diagnostics diagnostics)
      throws IOException {
    Scene scene = new SceneParser(diagnostics).read(scenePath);
    if (scene == null || diagnostics.hasErrors()) return null;
    Prepared prepared = prepare(weaver, tree, scene, options, workDir, diagnostics);
    if (prepared == null) return null;
    if (options.width() > 0) scene = scene.withSize(options.width(), options.height());
    RenderInputs inputs = prepared.inputs();
    Path vert = prepared.vertex();
    WeaveResult woven = prepared.weave();
    Frame wovenFrame =
        run(inputs, vert, prepared.fragment(), workDir.resolve("woven.img"), options, diagnostics);
    if (wovenFrame == null) return null;
    if (reference == null) return new Outcome(wovenFrame, null, woven);
    Frame referenceFrame =
        reference.vertex() == null
            ? renderFragment(reference.fragment(), inputs, vert, options, workDir, diagnostics)
            : renderPair(reference, weaver, scene, options, workDir, diagnostics);
    return referenceFrame == null ? null : new Outcome(wovenFrame, referenceFrame, woven);
  }

  /**
   * Everything the harness needs to draw a tree with a scene: the scene's data bound to the woven
   * interfaces (in the work folder), both stages' SPIR-V files, and the weave.
   */
  public record Prepared(RenderInputs inputs, Path vertex, Path fragment, WeaveResult weave) {
    /**
     * The harness's arguments for these inputs.
     *
     * @param image where the harness writes the picture
     * @return the arguments
     */
    public List<String> arguments(Path image) {
      return inputs.arguments(vertex, fragment, image);
    }
  }

  /**
   * Weaves {@code tree} for {@code scene} (its unitary transforms, or the options'), binds the
   * scene to the woven interfaces and compiles both stages into {@code workDir}, without running
   * the harness ({@code render} and the live preview share this).
   *
   * @param weaver the weaver
   * @param tree the tree file
   * @param scene the scene
   * @param options the weave options
   * @param workDir where the bound inputs and the SPIR-V are written
   * @param diagnostics where problems are reported
   * @return what the harness needs, or null after reporting a problem
   * @throws IOException when a file cannot be written
   */
  public static Prepared prepare(
      Weaver weaver, Path tree, Scene scene, Options options, Path workDir, Diagnostics diagnostics)
      throws IOException {
    SpaceModel spaces = SceneSpaces.declared(scene, options.unitary(), diagnostics);
    if (spaces == null) return null;
    WeaveResult woven = weaver.weave(request(tree, spaces, options));
    diagnostics.addAll(woven.diagnostics());
    if (!woven.succeeded()) return null;
    if (options.width() > 0) scene = scene.withSize(options.width(), options.height());
    Files.createDirectories(workDir);
    RenderInputs inputs =
        RenderInputs.prepare(
            scene, woven.vertex().shaderInterface(), woven.shaderInterface(), workDir, diagnostics);
    if (inputs == null || diagnostics.hasErrors()) return null;
    // Both stages compile at once: each is a glslang process, the slowest step of a preview's
    // redraw (0.4 s each on the loaded build machine, where the weave takes 10 to 50 ms).
    CompletableFuture<GlslangValidator.Result> vertexRun =
        CompletableFuture.supplyAsync(
            () ->
                new GlslangValidator()
                    .validate(woven.vertex().glsl(), Profile.VULKAN, Stage.VERTEX));
    GlslangValidator.Result fragmentRun =
        new GlslangValidator().validate(woven.glsl(), Profile.VULKAN, Stage.FRAGMENT);
    Path vert =
        written(
            vertexRun.join(), Stage.VERTEX, workDir.resolve("woven.vert.spv"), tree, diagnostics);
    Path frag =
        written(fragmentRun, Stage.FRAGMENT, workDir.resolve("woven.frag.spv"), tree, diagnostics);
    if (vert == null || frag == null) return null;
    return new Prepared(inputs, vert, frag, woven);
  }

  /**
   * The weave a render asks for: the weave options given (variants, coercion order, ...), both
   * stages, Vulkan, the declared spaces (the scene's, or the options' unitary transforms).
   *
   * @param tree the tree file
   * @param spaces the unitary transforms declared
   * @param options the weave options
   * @return the request
   */
  public static WeaveRequest request(Path tree, SpaceModel spaces, Options options) {
    return options
        .weaving()
        .apply(WeaveRequest.of(tree))
        .withProfile(Profile.VULKAN)
        .withVertexStage(true)
        .withSpaces(spaces);
  }

  /** A hand-written fragment shader with the woven vertex stage and the woven inputs. */
  private static Frame renderFragment(
      Path reference,
      RenderInputs inputs,
      Path vert,
      Options options,
      Path workDir,
      Diagnostics diagnostics)
      throws IOException {
    String hand;
    try {
      hand = Files.readString(reference);
    } catch (IOException e) {
      diagnostics.error(
          DiagnosticCode.FILE_UNREADABLE,
          new Position(reference.toString(), 1, 1),
          "cannot read the reference shader");
      return null;
    }
    Path handFrag =
        compile(
            hand, Stage.FRAGMENT, workDir.resolve("reference.frag.spv"), reference, diagnostics);
    if (handFrag == null) return null;
    return run(inputs, vert, handFrag, workDir.resolve("reference.img"), options, diagnostics);
  }

  /**
   * A hand-written pair: both stages compiled and reflected, typed by the weaver's atom library,
   * bound by the same scene into {@code reference/} of the work folder.
   */
  private static Frame renderPair(
      Reference reference,
      Weaver weaver,
      Scene scene,
      Options options,
      Path workDir,
      Diagnostics diagnostics)
      throws IOException {
    HandWrittenStage v =
        HandWrittenStage.compile(reference.vertex(), Stage.VERTEX, weaver.library(), diagnostics);
    HandWrittenStage f =
        HandWrittenStage.compile(
            reference.fragment(), Stage.FRAGMENT, weaver.library(), diagnostics);
    if (v == null || f == null || !HandWrittenStage.checkLinked(v, f, diagnostics)) return null;
    Path dir = workDir.resolve("reference");
    RenderInputs inputs =
        RenderInputs.prepare(scene, v.shaderInterface(), f.shaderInterface(), dir, diagnostics);
    if (inputs == null || diagnostics.hasErrors()) return null;
    Path vert = Files.write(dir.resolve("reference.vert.spv"), v.spirv());
    Path frag = Files.write(dir.resolve("reference.frag.spv"), f.spirv());
    return run(inputs, vert, frag, dir.resolve("reference.img"), options, diagnostics);
  }

  private static Path compile(
      String glsl, Stage stage, Path out, Path source, Diagnostics diagnostics) throws IOException {
    return written(
        new GlslangValidator().validate(glsl, Profile.VULKAN, stage),
        stage,
        out,
        source,
        diagnostics);
  }

  /** The SPIR-V of a glslang run written to {@code out}, or null after reporting its failure. */
  private static Path written(
      GlslangValidator.Result r, Stage stage, Path out, Path source, Diagnostics diagnostics)
      throws IOException {
    if (!r.accepted() || r.spirv() == null) {
      diagnostics.error(
          r.status() == GlslangValidator.Status.TOOL_MISSING
              ? DiagnosticCode.VALIDATION_TOOL_MISSING
              : DiagnosticCode.VALIDATION_REJECTED,
          new Position(source.toString(), 1, 1),
          "glslangValidator did not compile the "
              + stage.name().toLowerCase(java.util.Locale.ROOT)
              + " stage: "
              + r.output());
      return null;
    }
    Files.write(out, r.spirv());
    return out;
  }

  private static final Pattern FRAME =
      Pattern.compile(
          Pattern.quote(HarnessInterface.TIMINGS.frame())
              + " \\d+ "
              + Pattern.quote(HarnessInterface.TIMINGS.cpu())
              + " ([0-9.eE+-]+)");

  private static Frame run(
      RenderInputs inputs,
      Path vert,
      Path frag,
      Path image,
      Options options,
      Diagnostics diagnostics)
      throws IOException {
    if (!Files.isExecutable(options.harness())) {
      diagnostics.error(
          DiagnosticCode.VALIDATION_TOOL_MISSING,
          new Position(options.harness().toString(), 1, 1),
          "the weaver-render harness is not built; build it with: cmake -S render-tests/harness -B"
              + " render-tests/harness/build && cmake --build render-tests/harness/build");
      return null;
    }
    Path timings = image.resolveSibling(image.getFileName() + ".timings.txt");
    List<String> args = new ArrayList<>(inputs.arguments(vert, frag, image));
    args.addAll(
        List.of(
            "--frames",
            Integer.toString(Math.max(1, options.frames())),
            "--timings",
            timings.toString()));
    if (options.validation()) args.add("--validation");
    WeaverRender.Result r = new WeaverRender(options.harness()).run(args, 300);
    if (!r.ok()) {
      diagnostics.error(
          DiagnosticCode.VALIDATION_REJECTED,
          new Position(options.harness().toString(), 1, 1),
          "weaver-render failed (exit " + r.exitCode() + "):\n" + r.output().strip());
      return null;
    }
    String device = HarnessInterface.OutputLine.DEVICE.in(r.output());
    String driver = HarnessInterface.OutputLine.DRIVER_INFO.in(r.output());
    List<Double> frames = new ArrayList<>();
    double median = Double.NaN;
    String medianPrefix = HarnessInterface.TIMINGS.medianPrefix();
    for (String l : Files.readAllLines(timings)) {
      Matcher m = FRAME.matcher(l);
      if (m.find()) frames.add(Double.parseDouble(m.group(1)));
      if (l.startsWith(medianPrefix)) {
        median = Double.parseDouble(l.substring(medianPrefix.length()).trim());
      }
    }
    return new Frame(RenderedImage.read(image), device, driver, frames, median);
  }
}
