package org.shadeweaver.cli;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.source.Diagnostic;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.ParentCommand;

/** {@code weaver check TREE}: diagnostics only. */
@Command(name = "check", mixinStandardHelpOptions = true,
    description = "Check TREE and its atoms; print diagnostics only.")
final class CheckCommand implements Callable<Integer> {
  @ParentCommand WeaverCommand parent;
  @Mixin Options options;
  @Mixin SpaceOptions spaces;

  @Parameters(paramLabel = "TREE", description = "The tree file.")
  Path tree;

  @Override
  public Integer call() {
    AtomLibrary library = options.loadOrReport(parent.err);
    if (library == null) return Main.BAD_INPUT;
    List<Diagnostic> all = new Weaver(library).weave(spaces.apply(WeaveRequest.of(tree))).diagnostics();
    Options.print(all, parent.err);
    Options.summary(all, parent.err);
    return all.stream().anyMatch(Diagnostic::isError) ? Main.BAD_INPUT : Main.OK;
  }
}
