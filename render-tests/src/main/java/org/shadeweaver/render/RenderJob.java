package org.shadeweaver.render;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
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
import org.shadeweaver.validate.GlslangValidator;

/**
 * Renders a tree with a scene: weaves both stages for Vulkan, compiles them with glslang, lets
 * the scene compute what the shaders' interfaces ask for, and runs the {@code weaver-render}
 * harness on lavapipe. Optionally renders a hand-written fragment shader with the same vertex
 * stage and inputs, for comparison.
 */
public final class RenderJob {
  /** Where the harness is, how big, how many frames (timed), and an optional size override. */
  public record Options(Path harness, int width, int height, int frames, boolean validation) {}

  /** One rendered image with the device it ran on and its frame times. */
  public record Frame(RenderedImage image, String device, String driver, List<Double> frameMillis,
      double medianMillis) {}

  /** The woven render, and the reference's when one was given. */
  public record Outcome(Frame woven, Frame reference) {}

  /** The harness binary: {@code -Dweaver.render}, {@code $WEAVER_RENDER}, or the CMake build. */
  public static Path defaultHarness() {
    String p = System.getProperty("weaver.render", System.getenv("WEAVER_RENDER"));
    return Path.of(p != null ? p : "render-tests/harness/build/weaver-render");
  }

  private RenderJob() {}

  /** Returns null after reporting a problem (weaving, compiling, the scene or the harness). */
  public static Outcome render(Weaver weaver, Path tree, Path scenePath, Path reference,
      Options options, Path workDir, Diagnostics diagnostics) throws IOException {
    WeaveResult woven = weaver.weave(WeaveRequest.of(tree).withProfile(Profile.VULKAN).withVertexStage(true));
    diagnostics.addAll(woven.diagnostics());
    if (!woven.succeeded()) return null;
    Scene scene = new SceneParser(diagnostics).read(scenePath);
    if (scene == null || diagnostics.hasErrors()) return null;
    if (options.width() > 0) {
      scene = new Scene(scene.path(), scene.directory(), scene.mesh(), scene.model(), scene.camera(),
          scene.light(), scene.projector(), scene.uniforms(), scene.textures(), scene.shadow(),
          scene.background(), options.width(), options.height());
    }
    Files.createDirectories(workDir);
    RenderInputs inputs = RenderInputs.prepare(scene, woven.vertex().shaderInterface(),
        woven.shaderInterface(), workDir, diagnostics);
    if (inputs == null || diagnostics.hasErrors()) return null;
    Path vert = compile(woven.vertex().glsl(), Stage.VERTEX, workDir.resolve("woven.vert.spv"), tree, diagnostics);
    Path frag = compile(woven.glsl(), Stage.FRAGMENT, workDir.resolve("woven.frag.spv"), tree, diagnostics);
    if (vert == null || frag == null) return null;
    Frame wovenFrame = run(inputs, vert, frag, workDir.resolve("woven.img"), options, diagnostics);
    if (wovenFrame == null || reference == null) return wovenFrame == null ? null : new Outcome(wovenFrame, null);
    String hand;
    try {
      hand = Files.readString(reference);
    } catch (IOException e) {
      diagnostics.error(DiagnosticCode.FILE_UNREADABLE, new Position(reference.toString(), 1, 1),
          "cannot read the reference shader");
      return null;
    }
    Path handFrag = compile(hand, Stage.FRAGMENT, workDir.resolve("reference.frag.spv"), reference, diagnostics);
    if (handFrag == null) return null;
    Frame referenceFrame = run(inputs, vert, handFrag, workDir.resolve("reference.img"), options, diagnostics);
    return referenceFrame == null ? null : new Outcome(wovenFrame, referenceFrame);
  }

  private static Path compile(String glsl, Stage stage, Path out, Path source, Diagnostics diagnostics)
      throws IOException {
    GlslangValidator.Result r = new GlslangValidator().validate(glsl, Profile.VULKAN, stage);
    if (!r.accepted() || r.spirv() == null) {
      diagnostics.error(r.status() == GlslangValidator.Status.TOOL_MISSING
          ? DiagnosticCode.VALIDATION_TOOL_MISSING : DiagnosticCode.VALIDATION_REJECTED,
          new Position(source.toString(), 1, 1), "glslangValidator did not compile the "
          + stage.name().toLowerCase(java.util.Locale.ROOT) + " stage: " + r.output());
      return null;
    }
    Files.write(out, r.spirv());
    return out;
  }

  private static final Pattern FRAME = Pattern.compile("frame \\d+ cpu_ms ([0-9.eE+-]+)");

  private static Frame run(RenderInputs inputs, Path vert, Path frag, Path image, Options options,
      Diagnostics diagnostics) throws IOException {
    if (!Files.isExecutable(options.harness())) {
      diagnostics.error(DiagnosticCode.VALIDATION_TOOL_MISSING, new Position(options.harness().toString(), 1, 1),
          "the weaver-render harness is not built; build it with: cmake -S render-tests/harness -B"
          + " render-tests/harness/build && cmake --build render-tests/harness/build");
      return null;
    }
    Path timings = image.resolveSibling(image.getFileName() + ".timings.txt");
    List<String> args = new ArrayList<>(inputs.arguments(vert, frag, image));
    args.addAll(List.of("--frames", Integer.toString(Math.max(1, options.frames())), "--timings",
        timings.toString()));
    if (options.validation()) args.add("--validation");
    WeaverRender.Result r = new WeaverRender(options.harness()).run(args, 300);
    if (!r.ok()) {
      diagnostics.error(DiagnosticCode.VALIDATION_REJECTED, new Position(options.harness().toString(), 1, 1),
          "weaver-render failed (exit " + r.exitCode() + "):\n" + r.output().strip());
      return null;
    }
    String device = line(r.output(), "device: ");
    String driver = line(r.output(), "driver-info: ");
    List<Double> frames = new ArrayList<>();
    double median = Double.NaN;
    for (String l : Files.readAllLines(timings)) {
      Matcher m = FRAME.matcher(l);
      if (m.find()) frames.add(Double.parseDouble(m.group(1)));
      if (l.startsWith("median_cpu_ms ")) median = Double.parseDouble(l.substring(14).trim());
    }
    return new Frame(RenderedImage.read(image), device, driver, frames, median);
  }

  private static String line(String output, String prefix) {
    for (String l : output.split("\n")) if (l.startsWith(prefix)) return l.substring(prefix.length()).strip();
    return "";
  }
}
