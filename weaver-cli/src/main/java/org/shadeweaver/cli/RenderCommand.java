package org.shadeweaver.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.TreeSet;
import java.util.concurrent.Callable;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.render.GoldenImages;
import org.shadeweaver.render.RenderJob;
import org.shadeweaver.render.RenderedImage;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.space.SpaceChoice;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.ParentCommand;

/** {@code weaver render TREE --scene SCENE -o image.png}: renders offscreen on lavapipe. */
@Command(
    name = "render",
    mixinStandardHelpOptions = true,
    description = {
      "Render TREE with SCENE offscreen on lavapipe and write a PNG.",
      "The float image is clamped to [0, 1] and encoded with the sRGB transfer function."
    })
final class RenderCommand implements Callable<Integer> {
  @ParentCommand WeaverCommand parent;
  @Mixin Options options;
  @Mixin WeaveOptions weaving;

  @Parameters(paramLabel = "TREE", description = "The tree file.")
  Path tree;

  @Option(names = "--scene", required = true, paramLabel = "SCENE", description = "The scene file.")
  Path scene;

  @Option(
      names = {"-o", "--output"},
      paramLabel = "FILE.png",
      description = "The image (required unless --nodes).")
  Path output;

  @Option(
      names = "--node",
      paramLabel = "ID",
      description =
          "Render the value of node ID instead of the tree's output: a scalar as grey, a colour"
              + " as itself, a direction or normal as 0.5 + 0.5 v, a texture coordinate as"
              + " red-green.")
  String node;

  @Option(
      names = "--nodes",
      paramLabel = "DIR",
      description =
          "Write one thumbnail per node into DIR (ID.png, "
              + NodePreviews.THUMBNAIL
              + "x"
              + NodePreviews.THUMBNAIL
              + " unless --size says otherwise); nodes with no preview are listed.")
  Path nodesDir;

  @Option(names = "--size", paramLabel = "WxH", description = "Image size (default: the scene's).")
  String size;

  @Option(
      names = "--frames",
      paramLabel = "N",
      description = "Frames to render and time (default 1).")
  int frames = 1;

  @Option(
      names = "--reference",
      paramLabel = "HAND.frag",
      description =
          "Also render this hand-written Vulkan fragment shader with the same scene;"
              + " print the image difference and the time ratio.")
  Path reference;

  @Option(
      names = "--reference-vertex",
      paramLabel = "HAND.vert",
      description =
          "The reference's own vertex shader: render the hand-written pair with its own"
              + " varyings and uniforms, bound by the scene by name and the atom library's types"
              + " (default: the woven vertex stage and the woven interface).")
  Path referenceVertex;

  @Option(names = "--validation-layer", description = "Run under the Khronos validation layer.")
  boolean validationLayer;

  @Override
  public Integer call() throws IOException {
    int[] wh = parseSize(size, parent.err);
    if (wh == null) return Main.USAGE;
    int width = wh[0];
    int height = wh[1];
    if ((output == null) == (nodesDir == null)) {
      parent.err.println("weaver: render writes -o FILE.png or --nodes DIR (one of them)");
      return Main.USAGE;
    }
    if (nodesDir != null && (node != null || reference != null)) {
      parent.err.println("weaver: --nodes renders every node: no --node or --reference with it");
      return Main.USAGE;
    }
    if (referenceVertex != null && reference == null) {
      parent.err.println("weaver: --reference-vertex needs --reference HAND.frag");
      return Main.USAGE;
    }
    Report diagnostics = new Report(parent.err);
    AtomLibrary library = options.load(diagnostics);
    if (library == null || !weaving.knownVariants(library, diagnostics)) {
      return diagnostics.finish();
    }
    if (nodesDir != null) {
      return thumbnails(
          new Weaver(library),
          width == 0 ? NodePreviews.THUMBNAIL : width,
          height == 0 ? NodePreviews.THUMBNAIL : height,
          diagnostics);
    }
    Diagnostics d = new Diagnostics();
    Path work = Files.createTempDirectory("weaver-render");
    RenderJob.Options job =
        new RenderJob.Options(
            RenderJob.defaultHarness(),
            width,
            height,
            frames,
            validationLayer,
            weaving.unitaryOrNull(),
            r -> weaving.apply(r).withOutput(node));
    RenderJob.Outcome o =
        RenderJob.render(
            new Weaver(library),
            tree,
            scene,
            reference == null ? null : new RenderJob.Reference(reference, referenceVertex),
            job,
            work,
            d);
    diagnostics.add(d.list());
    if (o == null || diagnostics.hasErrors()) return diagnostics.finish();
    if (o.woven().image().nonFiniteCount() != 0) {
      parent.err.println(
          "weaver: the woven shader rendered "
              + o.woven().image().nonFiniteCount()
              + " non-finite values");
      parent.err.println(Report.BUG);
      return Main.INTERNAL;
    }
    o.woven().image().writePng(output, false);
    parent.out.println("device: " + o.woven().device());
    SpaceChoice chosen = o.weave().spaces();
    if (chosen != null && !chosen.spaces().isEmpty()) {
      StringBuilder line = new StringBuilder("spaces:");
      chosen
          .spaces()
          .forEach((node, space) -> line.append(' ').append(node).append('=').append(space));
      line.append(" (unitary: ")
          .append(
              chosen.assumptions().isEmpty()
                  ? "none"
                  : String.join(",", new TreeSet<>(chosen.assumptions())))
          .append(')');
      parent.out.println(line);
    }
    report("woven", output, o.woven());
    if (o.reference() != null) {
      Path refPng =
          output.resolveSibling(
              output.getFileName().toString().replaceFirst("(\\.png)?$", ".reference.png"));
      o.reference().image().writePng(refPng, false);
      report("hand-written", refPng, o.reference());
      RenderedImage a = o.woven().image();
      RenderedImage b = o.reference().image();
      double max = 0;
      double sum = 0;
      for (int i = 0; i < a.rgba().length; i++) {
        double diff = Math.abs(a.rgba()[i] - b.rgba()[i]);
        max = Math.max(max, diff);
        sum += diff * diff;
      }
      parent.out.printf(
          java.util.Locale.ROOT,
          "difference: max %.3g, RMSE %.3g (float); %s (8-bit sRGB)%n",
          max,
          Math.sqrt(sum / a.rgba().length),
          GoldenImages.compare(b.toBufferedImage(false), a.toBufferedImage(false)));
      parent.out.printf(
          java.util.Locale.ROOT,
          "time ratio woven/hand-written: %.3f (medians)%n",
          o.woven().medianMillis() / o.reference().medianMillis());
    }
    parent.out.flush();
    return diagnostics.finish();
  }

  /** {@code --nodes DIR}: one preview per node, each written as it is rendered. */
  private int thumbnails(Weaver weaver, int width, int height, Report report) throws IOException {
    Diagnostics d = new Diagnostics();
    java.util.List<String> ids =
        NodePreviews.nodesOf(weaver, weaving.apply(org.shadeweaver.WeaveRequest.of(tree)), d);
    report.add(d.list());
    if (ids == null) return report.finish();
    try {
      Files.createDirectories(nodesDir);
    } catch (IOException e) {
      parent.err.println("weaver: cannot create " + nodesDir + ": " + e.getMessage());
      return Main.USAGE;
    }
    Path work = Files.createTempDirectory("weaver-previews");
    int i = 0;
    for (String id : ids) {
      NodePreviews.Preview p =
          NodePreviews.render(
              weaver,
              tree,
              scene,
              id,
              width,
              height,
              weaving.unitaryOrNull(),
              weaving::apply,
              work.resolve("n" + i++));
      if (p.image() == null) {
        parent.out.println("node " + id + ": no preview (" + p.errors().get(0).message() + ")");
        continue;
      }
      Path png = nodesDir.resolve(id + ".png");
      p.image().writePng(png, false);
      parent.out.println("node " + id + ": " + png);
    }
    parent.out.flush();
    return report.finish();
  }

  /**
   * {@code --size WxH} as {width, height}; {0, 0} when not given (the scene's); null after printing
   * why it is no size.
   */
  static int[] parseSize(String size, java.io.PrintStream err) {
    if (size == null) return new int[] {0, 0};
    String[] wh = size.toLowerCase(java.util.Locale.ROOT).split("x");
    int width;
    int height;
    try {
      width = Integer.parseInt(wh[0]);
      height = Integer.parseInt(wh[1]);
    } catch (RuntimeException e) {
      err.println("weaver: --size reads WxH, such as 256x256, not '" + size + "'");
      return null;
    }
    if (width < 1 || height < 1 || width > 8192 || height > 8192) {
      err.println("weaver: --size must be between 1x1 and 8192x8192");
      return null;
    }
    return new int[] {width, height};
  }

  private boolean isReference(String path) {
    return path.equals(String.valueOf(reference)) || path.equals(String.valueOf(referenceVertex));
  }

  private void report(String what, Path png, RenderJob.Frame f) {
    parent.out.printf(
        java.util.Locale.ROOT,
        "%s: %s, %dx%d, median %.3f ms over %d frame%s, %d non-finite values%n",
        what,
        png,
        f.image().width(),
        f.image().height(),
        f.medianMillis(),
        f.frameMillis().size(),
        f.frameMillis().size() == 1 ? "" : "s",
        f.image().nonFiniteCount());
  }
}
