package org.shadeweaver.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.render.GoldenRun;
import org.shadeweaver.render.RenderJob;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.ParentCommand;

/** {@code weaver golden DIR}: renders every tree with a scene and a golden image, and compares. */
@Command(
    name = "golden",
    mixinStandardHelpOptions = true,
    description = {
      "Render every NAME.tree under DIR whose folder has scene.scene and golden/NAME.png,"
          + " compare with the golden, and write an HTML and a JUnit XML report.",
      "Exits 1 on any mismatch or non-finite pixel. --update rewrites the goldens instead."
    })
final class GoldenCommand implements Callable<Integer> {
  @ParentCommand WeaverCommand parent;
  @Mixin Options options;
  @Mixin WeaveOptions weaving;

  @Parameters(paramLabel = "DIR", description = "The folder of trees.")
  Path dir;

  @Option(
      names = "--update",
      description = "Rewrite the golden images (and make missing ones); list what changed.")
  boolean update;

  @Option(
      names = "--report",
      paramLabel = "DIR",
      description = "Report folder (default target/golden-report).")
  Path report = Path.of("target/golden-report");

  @Option(names = "--validation-layer", description = "Run under the Khronos validation layer.")
  boolean validationLayer;

  @Override
  public Integer call() throws IOException {
    Report diagnostics = new Report(parent.err);
    AtomLibrary library = options.load(diagnostics);
    if (library == null || !weaving.knownVariants(library, diagnostics)) {
      return diagnostics.finish();
    }
    // --unitary replaces every scene's own unitary statement; without it each scene's holds.
    GoldenRun.Report r =
        GoldenRun.run(
            new Weaver(library),
            dir,
            update,
            new RenderJob.Options(
                RenderJob.defaultHarness(),
                0,
                0,
                1,
                validationLayer,
                weaving.unitaryOrNull(),
                weaving::apply),
            report);
    // Nothing on stdout unless every image matches: a failing command prints to stderr only.
    for (GoldenRun.Result x : r.results()) {
      (r.passed() ? parent.out : parent.err).println(x.c().name() + ": " + GoldenRun.summary(x));
    }
    if (!r.passed()) {
      parent.err.println("rendered with " + r.driver() + "; goldens made with " + r.goldenDriver());
      parent.err.println("report: " + report.resolve("index.html"));
      return Main.BAD_INPUT;
    }
    parent.out.println(
        r.results().size()
            + " golden image"
            + (r.results().size() == 1 ? "" : "s")
            + (update ? " checked, rewritten where changed" : " match")
            + " ("
            + r.driver()
            + ")");
    return Main.OK;
  }
}
