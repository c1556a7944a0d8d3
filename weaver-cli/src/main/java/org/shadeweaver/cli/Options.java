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

  AtomLibrary.Loaded load() {
    return AtomLibrary.load(atomFolders, !noStandardAtoms);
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
