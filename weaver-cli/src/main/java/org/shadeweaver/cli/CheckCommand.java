package org.shadeweaver.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.ParentCommand;

/** {@code weaver check TREE}: diagnostics only. */
@Command(
    name = "check",
    mixinStandardHelpOptions = true,
    description = "Check TREE and its atoms; print diagnostics only.")
final class CheckCommand implements Callable<Integer> {
  @ParentCommand WeaverCommand parent;
  @Mixin Options options;
  @Mixin WeaveOptions weaving;

  @Parameters(paramLabel = "TREE", description = "The tree file.")
  Path tree;

  @Override
  public Integer call() {
    Report report = new Report(parent.err);
    AtomLibrary library = options.load(report);
    if (library == null || !weaving.knownVariants(library, report)) return report.finish();
    report.add(new Weaver(library).weave(weaving.apply(WeaveRequest.of(tree))).diagnostics());
    return report.finish();
  }
}
