package org.shadeweaver.cli;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.render.RenderJob;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.ParentCommand;

/**
 * {@code weaver preview TREE --scene SCENE}: a window that shows the tree rendered with the scene
 * on lavapipe, woven again and redrawn when the tree, an import, an atom file or the scene changes.
 * The loop is {@link PreviewSession}'s.
 */
@Command(
    name = "preview",
    mixinStandardHelpOptions = true,
    description = {
      "Show TREE rendered with SCENE in a window (GLFW, lavapipe), woven and redrawn when the"
          + " tree, its imports, the atom files or the scene change (looked at every 200 ms). A"
          + " change that does not weave prints its diagnostics and keeps the last good picture.",
      "Mouse: drag with the left button to orbit, scroll to zoom. Keys: V next --variant choice,"
          + " N next node preview, R reset the camera, Q or Escape quit.",
      "Stdin, one command a line (for scripts): capture FILE.png (the window's picture),"
          + " key NAME, orbit DX DY, zoom STEPS (as if pressed, dragged, scrolled), quit. Stdout: 'shown N (...)' each time a new picture is"
          + " on screen, 'captured FILE.png'."
    })
final class PreviewCommand implements Callable<Integer> {
  @ParentCommand WeaverCommand parent;
  @Mixin Options options;
  @Mixin WeaveOptions weaving;

  @Parameters(paramLabel = "TREE", description = "The tree file.")
  Path tree;

  @Option(names = "--scene", required = true, paramLabel = "SCENE", description = "The scene file.")
  Path scene;

  @Option(
      names = "--size",
      paramLabel = "WxH",
      description = "Window size (default: the scene's image).")
  String size;

  @Override
  public Integer call() throws IOException, InterruptedException {
    int[] wh = RenderCommand.parseSize(size, parent.err);
    if (wh == null) return Main.USAGE;
    Report report = new Report(parent.err);
    AtomLibrary library = options.load(report);
    // A wrong option or variant is a usage error before any window opens; later atom edits that
    // remove a variant are reported like any other broken edit.
    if (library == null || !weaving.knownVariants(library, report)) return report.finish();
    Path harness = RenderJob.defaultHarness();
    String missing = missingHarness(harness);
    if (missing != null) {
      Diagnostics d = new Diagnostics();
      d.error(
          DiagnosticCode.VALIDATION_TOOL_MISSING, new Position(harness.toString(), 1, 1), missing);
      report.add(d.list());
      return report.finish();
    }
    PreviewSession session =
        new PreviewSession(
            parent.out,
            parent.err,
            System.in,
            options,
            weaving,
            tree,
            scene,
            harness,
            wh[0],
            wh[1]);
    return session.run(library);
  }

  /** Why the harness cannot open a window, or null when it can. */
  private static String missingHarness(Path harness) throws IOException, InterruptedException {
    String build =
        "build it with: cmake -S render-tests/harness -B render-tests/harness/build && cmake"
            + " --build render-tests/harness/build";
    if (!Files.isExecutable(harness)) return "the weaver-render harness is not built; " + build;
    Process p =
        new ProcessBuilder(harness.toString(), "--version").redirectErrorStream(true).start();
    String version = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
    p.waitFor();
    if (!version.contains("preview: glfw")) {
      return "this weaver-render was built without its GLFW window ("
          + version.strip()
          + "); install"
          + " libglfw3-dev and "
          + build;
    }
    return null;
  }
}
