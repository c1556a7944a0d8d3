package org.shadeweaver.cli;

import java.io.PrintStream;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/**
 * The top-level command: it only dispatches to a subcommand. {@link Main} adds the subcommands
 * ({@link #SUBCOMMANDS}), only the one a command line names when it names one.
 */
@Command(
    name = "weaver",
    mixinStandardHelpOptions = true,
    version = "weaver 0.1.0",
    description = "Weaves abstract shade trees of GLSL atoms into shaders.",
    exitCodeListHeading = "%nExit codes:%n",
    exitCodeList = {
      "0:success",
      "1:bad input (diagnostics on stderr)",
      "2:bad usage",
      "3:internal error (a weaver bug; glslang rejecting woven output is one)",
      "4:a required external tool is missing"
    })
final class WeaverCommand implements Runnable {
  /** Every subcommand by its name, in the order help lists them. */
  static final Map<String, Class<?>> SUBCOMMANDS = subcommands();

  private static Map<String, Class<?>> subcommands() {
    Map<String, Class<?>> all = new LinkedHashMap<>();
    for (Class<?> c :
        List.of(
            WeaveCommand.class,
            CheckCommand.class,
            AtomsCommand.class,
            RenderCommand.class,
            GoldenCommand.class,
            DiagramCommand.class,
            ExplainCommand.class,
            PreviewCommand.class)) {
      all.put(c.getAnnotation(Command.class).name(), c);
    }
    return Collections.unmodifiableMap(all);
  }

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
