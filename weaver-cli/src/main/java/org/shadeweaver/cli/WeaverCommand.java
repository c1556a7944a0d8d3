package org.shadeweaver.cli;

import java.io.PrintStream;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/** The top-level command: it only dispatches to a subcommand. */
@Command(
    name = "weaver",
    mixinStandardHelpOptions = true,
    version = "weaver 0.1.0",
    description = "Weaves abstract shade trees of GLSL atoms into shaders.",
    subcommands = {
      WeaveCommand.class,
      CheckCommand.class,
      AtomsCommand.class,
      RenderCommand.class,
      GoldenCommand.class,
      DiagramCommand.class,
      ExplainCommand.class,
      PreviewCommand.class
    },
    exitCodeListHeading = "%nExit codes:%n",
    exitCodeList = {
      "0:success",
      "1:bad input (diagnostics on stderr)",
      "2:bad usage",
      "3:internal error (a weaver bug; glslang rejecting woven output is one)",
      "4:a required external tool is missing"
    })
final class WeaverCommand implements Runnable {
  final PrintStream out;
  final PrintStream err;
  @Spec CommandSpec spec;

  WeaverCommand(PrintStream out, PrintStream err) {
    this.out = out;
    this.err = err;
  }

  @Override
  public void run() {
    throw new ParameterException(
        spec.commandLine(), "missing subcommand: weave, check, atoms, render or golden");
  }
}
