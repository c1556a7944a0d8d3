package org.shadeweaver.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.tree.ImportPolicy;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.ParentCommand;

/** {@code weaver explain TREE [--json]}: why every input reads what it reads. */
@Command(
    name = "explain",
    mixinStandardHelpOptions = true,
    description =
        "Explain how TREE weaves: for every input of every node the link chosen, its coercion"
            + " path with each step's types and cost, the runner-up and why it lost; each node's"
            + " stage and, for space-free nodes, its space.")
final class ExplainCommand implements Callable<Integer> {
  @ParentCommand WeaverCommand parent;
  @Mixin Options options;
  @Mixin WeaveOptions weaving;

  @Parameters(paramLabel = "TREE", description = "The tree file.")
  Path tree;

  @Option(names = "--json", description = "Print JSON (docs/explain.schema.json) instead of text.")
  boolean json;

  @Option(
      names = "--include",
      paramLabel = "DIR",
      description =
          "Also look for imported trees in DIR, after the importing file's folder; repeatable.")
  List<Path> includes = new ArrayList<>();

  /**
   * Weaves both stages, so per-vertex work shows in the vertex stage; a tree whose vertex stage
   * cannot be woven (its atoms need attributes no mesh has) is explained by its fragment stage.
   */
  @Override
  public Integer call() {
    Report report = new Report(parent.err);
    AtomLibrary library = options.load(report);
    if (library == null || !weaving.knownVariants(library, report)) return report.finish();
    Weaver weaver = new Weaver(library);
    WeaveRequest request =
        weaving.apply(WeaveRequest.of(tree)).withImports(ImportPolicy.searching(includes));
    WeaveResult result = weaver.weave(request.withVertexStage(true));
    if (!result.succeeded()) result = weaver.weave(request);
    report.add(result.diagnostics());
    if (!result.succeeded()) return report.finish();
    Explanation explanation = new Explanation(result);
    int exit = report.finish();
    if (exit == Main.OK) parent.out.print(json ? explanation.json() : explanation.text());
    return exit;
  }
}
