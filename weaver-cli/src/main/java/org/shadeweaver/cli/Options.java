package org.shadeweaver.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.shadeweaver.atoms.AtomLibrary;
import picocli.CommandLine.Option;

/** Options every subcommand shares: where the atoms come from. */
final class Options {
  @Option(
      names = "--atoms",
      paramLabel = "DIR",
      description = "Also load the atom files (*.atom, *.glsl) in DIR; repeatable.")
  List<Path> atomFolders = new ArrayList<>();

  @Option(
      names = "--no-standard-atoms",
      description = "Load only the --atoms folders (the standard type registry stays).")
  boolean noStandardAtoms;

  /**
   * Loads the atoms and reports what loading found; returns null when there were errors, so a
   * command ends with {@link Report#finish()}.
   */
  AtomLibrary load(Report report) {
    AtomLibrary.Loaded loaded = AtomLibrary.load(atomFolders, !noStandardAtoms);
    report.add(loaded.diagnostics());
    return loaded.hasErrors() ? null : loaded.library();
  }
}
