package org.shadeweaver.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.UnaryOperator;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.program.WovenNode;
import org.shadeweaver.render.RenderJob;
import org.shadeweaver.render.RenderedImage;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.Diagnostics;

/**
 * Node previews: the value of one tree node rendered as the pixel colour (weaver-core weaves the
 * tree with that node as the output, through a preview atom chosen by its semantic type: a scalar
 * as grey, a colour as itself, a direction or normal as 0.5 + 0.5 v, a texture coordinate as
 * red-green), on lavapipe with the tree's scene. {@code weaver render --node/--nodes} and {@code
 * weaver diagram --html} use it.
 */
final class NodePreviews {
  /** The size of a thumbnail when none is asked for. */
  static final int THUMBNAIL = 128;

  private NodePreviews() {}

  /** One node's preview, or the reason it has none (its errors). */
  record Preview(String node, RenderedImage image, List<Diagnostic> errors) {}

  /**
   * The tree nodes a preview can be asked for, in the order the woven program computes them: every
   * node the tree's output depends on. Null after reporting why the tree does not weave.
   */
  static List<String> nodesOf(Weaver weaver, WeaveRequest request, Diagnostics diagnostics) {
    WeaveResult r = weaver.weave(request);
    if (!r.succeeded()) {
      diagnostics.addAll(r.diagnostics());
      return null;
    }
    Set<String> ids = new LinkedHashSet<>();
    for (WovenNode n : r.program().nodes()) {
      if (n.role() == WovenNode.Role.ATOM && n.treeId() != null) ids.add(n.treeId());
    }
    return new ArrayList<>(ids);
  }

  /**
   * Renders node {@code id}; its errors (a value with no preview, such as a sampler or a point)
   * come back in the preview rather than in {@code diagnostics}, and its warnings are dropped (the
   * scene sets uniforms a part of the tree does not read).
   */
  static Preview render(
      Weaver weaver,
      Path tree,
      Path scene,
      String id,
      int width,
      int height,
      java.util.Set<String> unitary,
      UnaryOperator<WeaveRequest> weaving,
      Path work)
      throws IOException {
    Diagnostics d = new Diagnostics();
    RenderJob.Options job =
        new RenderJob.Options(
            RenderJob.defaultHarness(),
            width,
            height,
            1,
            false,
            unitary,
            r -> weaving.apply(r).withOutput(id));
    Files.createDirectories(work);
    RenderJob.Outcome o =
        RenderJob.render(weaver, tree, scene, (RenderJob.Reference) null, job, work, d);
    List<Diagnostic> errors = d.list().stream().filter(Diagnostic::isError).toList();
    if (o == null || !errors.isEmpty()) return new Preview(id, null, errors);
    return new Preview(id, o.woven().image(), List.of());
  }

  /** Every node's preview, in {@link #nodesOf} order; null when the tree does not weave. */
  static Map<String, Preview> renderAll(
      Weaver weaver,
      Path tree,
      Path scene,
      int width,
      int height,
      java.util.Set<String> unitary,
      UnaryOperator<WeaveRequest> weaving,
      Diagnostics diagnostics)
      throws IOException {
    List<String> ids = nodesOf(weaver, weaving.apply(WeaveRequest.of(tree)), diagnostics);
    if (ids == null) return null;
    Path work = Files.createTempDirectory("weaver-previews");
    Map<String, Preview> out = new LinkedHashMap<>();
    int i = 0;
    for (String id : ids) {
      out.put(
          id,
          render(
              weaver, tree, scene, id, width, height, unitary, weaving, work.resolve("n" + i++)));
    }
    return out;
  }

  /** The scene beside a tree ({@code scene.scene} in its folder), or null when there is none. */
  static Path sceneBeside(Path tree) {
    Path dir = tree.toAbsolutePath().getParent();
    Path scene = dir == null ? null : dir.resolve("scene.scene");
    return scene != null && Files.isRegularFile(scene) ? scene : null;
  }
}
