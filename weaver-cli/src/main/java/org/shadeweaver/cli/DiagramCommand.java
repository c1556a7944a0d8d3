package org.shadeweaver.cli;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.Callable;
import javax.imageio.ImageIO;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.diagram.TreeDiagram;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeParser;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.ParentCommand;

/** {@code weaver diagram TREE -o FILE}: draws the tree, its features and, asked, its coercions. */
@Command(
    name = "diagram",
    mixinStandardHelpOptions = true,
    description =
        "Draw TREE as SVG: its nodes laid out by the Eclipse Layout Kernel, its features"
            + " outlined as in the AST paper's editor.")
final class DiagramCommand implements Callable<Integer> {
  @ParentCommand WeaverCommand parent;
  @Mixin Options options;

  @Parameters(paramLabel = "TREE", description = "The tree file.")
  Path tree;

  @Option(
      names = {"-o", "--output"},
      paramLabel = "FILE",
      required = true,
      description = "Write the diagram here.")
  Path output;

  @Option(
      names = "--woven",
      description =
          "Draw the woven stage beside the tree: every inserted coercion, dimmed, with"
              + " its types, its cost and the nodes it feeds.")
  boolean woven;

  @Option(
      names = "--html",
      description =
          "Write one HTML page: the diagram, each node's preview beside it (rendered on lavapipe"
              + " with the scene, as weaver render --node does) and a table of the nodes and their"
              + " links.")
  boolean html;

  @Option(
      names = "--scene",
      paramLabel = "SCENE",
      description =
          "With --html: the scene the previews are rendered with (default: scene.scene beside the"
              + " tree; without one the page has no previews).")
  Path scene;

  @Option(names = "--no-previews", description = "With --html: no node previews.")
  boolean noPreviews;

  @Override
  public Integer call() throws IOException {
    Report report = new Report(parent.err);
    AtomLibrary library = options.load(report);
    if (library == null) return report.finish();
    WeaveResult result = new Weaver(library).weave(WeaveRequest.of(tree));
    report.add(result.diagnostics());
    if (!result.succeeded()) return report.finish();
    // The tree as written (the weave above read and checked it the same way): its nodes, arrows
    // and features are what the diagram draws.
    Diagnostics again = new Diagnostics();
    SourceFile source = SourceFile.read(tree, again);
    ShadeTree parsed = source == null ? null : new TreeParser(again).parse(source);
    if (parsed == null || again.hasErrors()) {
      report.add(again.list());
      return report.finish();
    }
    TreeDiagram diagram = TreeDiagram.of(parsed, result.program());
    TreeDiagram.View view = woven ? TreeDiagram.View.WOVEN : TreeDiagram.View.ABSTRACT;
    Map<String, TreeDiagram.Thumbnail> thumbnails = null;
    Path sceneFile = scene != null ? scene : NodePreviews.sceneBeside(tree);
    if (html && !noPreviews && sceneFile != null) {
      thumbnails = thumbnails(library, sceneFile, report);
      if (thumbnails == null) return report.finish();
    }
    try {
      Files.writeString(
          output,
          html ? diagram.html(view, thumbnails) : diagram.svg(view),
          StandardCharsets.UTF_8);
    } catch (IOException e) {
      parent.err.println("weaver: error: cannot write: " + e.getMessage());
      return Main.BAD_INPUT;
    }
    return report.finish();
  }

  /** Every node's preview as PNG bytes; null after reporting why the scene or tree fails. */
  private Map<String, TreeDiagram.Thumbnail> thumbnails(
      AtomLibrary library, Path sceneFile, Report report) throws IOException {
    Diagnostics d = new Diagnostics();
    Map<String, NodePreviews.Preview> previews =
        NodePreviews.renderAll(
            new Weaver(library),
            tree,
            sceneFile,
            NodePreviews.THUMBNAIL,
            NodePreviews.THUMBNAIL,
            null,
            r -> r,
            d);
    report.add(d.list());
    if (previews == null) return null;
    Map<String, TreeDiagram.Thumbnail> out = new LinkedHashMap<>();
    for (NodePreviews.Preview p : previews.values()) {
      boolean inputError =
          p.errors().stream()
              .allMatch(e -> e.code().category() == DiagnosticCode.Category.BAD_INPUT);
      if (p.image() == null && !inputError) {
        // The harness is missing or failed: no page that silently lacks its previews.
        report.add(p.errors());
        return null;
      }
      if (p.image() == null) {
        out.put(p.node(), new TreeDiagram.Thumbnail(null, p.errors().get(0).message()));
        continue;
      }
      ByteArrayOutputStream png = new ByteArrayOutputStream();
      ImageIO.write(p.image().toBufferedImage(false), "png", png);
      out.put(p.node(), new TreeDiagram.Thumbnail(png.toByteArray(), null));
    }
    return out;
  }
}
