package org.shadeweaver.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.source.Diagnostic;
import picocli.CommandLine.Option;

/** Options every subcommand shares: where the atoms come from. */
final class Options {
  @Option(names = "--atoms", paramLabel = "DIR",
      description = "Also load the atom files (*.atom, *.glsl) in DIR; repeatable.")
  List<Path> atomFolders = new ArrayList<>();

  @Option(names = "--no-standard-atoms",
      description = "Load only the --atoms folders (the standard type registry stays).")
  boolean noStandardAtoms;

  /**
   * Loads the atoms and prints what loading reported; returns null (after a summary) when there
   * were errors, so a command returns {@link Main#BAD_INPUT}.
   */
  AtomLibrary loadOrReport(java.io.PrintStream err) {
    AtomLibrary.Loaded loaded = AtomLibrary.load(atomFolders, !noStandardAtoms);
    print(loaded.diagnostics(), err);
    if (!loaded.hasErrors()) return loaded.library();
    summary(loaded.diagnostics(), err);
    return null;
  }

  /** Prints diagnostics, errors and warnings alike, in the order found. */
  static void print(List<Diagnostic> diagnostics, java.io.PrintStream err) {
    for (Diagnostic d : diagnostics) err.println(d.format());
  }

  static void summary(List<Diagnostic> diagnostics, java.io.PrintStream err) {
    long errors = diagnostics.stream().filter(Diagnostic::isError).count();
    if (errors > 0) err.println(errors + (errors == 1 ? " error" : " errors"));
  }
}
