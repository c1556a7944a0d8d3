package org.shadeweaver.cli;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.List;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Limits;

/**
 * What one command reports, printed to stderr as it comes (at most {@link Limits#MAX_DIAGNOSTICS} a
 * run, then a count), and the one place that turns it into the exit code: the worst category among
 * the errors, by {@link #exitCode}. Subcommands never print an "internal error" of their own; an
 * error of category {@code INTERNAL} gets the one footer here.
 */
final class Report {
  private final PrintStream err;
  private final List<Diagnostic> all = new ArrayList<>();
  private int printed;
  private int hidden;

  Report(PrintStream err) {
    this.err = err;
  }

  /** Prints and keeps diagnostics, errors and warnings alike, in the order found. */
  void add(List<Diagnostic> diagnostics) {
    for (Diagnostic d : diagnostics) {
      all.add(d);
      if (printed < Limits.MAX_DIAGNOSTICS) {
        err.println(d.format());
        printed++;
      } else {
        hidden++;
      }
    }
  }

  boolean hasErrors() {
    return all.stream().anyMatch(Diagnostic::isError);
  }

  /** Ends the report (what was left out, the error count, the bug footer) and says how to exit. */
  int finish() {
    if (hidden > 0) {
      err.println(
          hidden
              + " more diagnostics not shown (at most "
              + Limits.MAX_DIAGNOSTICS
              + " are printed a run)");
    }
    long errors =
        all.stream()
            .filter(Diagnostic::isError)
            .filter(d -> d.code() != DiagnosticCode.LIMIT_DIAGNOSTICS)
            .count();
    if (errors > 0) {
      err.println(
          errors
              + (errors == 1 ? " error" : " errors")
              + (all.stream().anyMatch(d -> d.code() == DiagnosticCode.LIMIT_DIAGNOSTICS)
                  ? " and more"
                  : ""));
    }
    int code = exitCode(all);
    if (code == Main.INTERNAL) err.println(BUG);
    err.flush();
    return code;
  }

  /** The footer of every internal error, diagnostic or exception. */
  static final String BUG =
      "internal error: this is a bug in the weaver, not in the input; please"
          + " report it with the tree and atoms that caused it";

  /**
   * The exit code of a run that reported {@code diagnostics}: 0 without errors, else by the worst
   * category among the errors: internal (3), then a missing tool (4), bad usage (2), bad input (1).
   */
  static int exitCode(List<Diagnostic> diagnostics) {
    boolean internal = false;
    boolean tool = false;
    boolean usage = false;
    boolean input = false;
    for (Diagnostic d : diagnostics) {
      if (!d.isError()) continue;
      switch (d.code().category()) {
        case INTERNAL -> internal = true;
        case TOOL_MISSING -> tool = true;
        case BAD_USAGE -> usage = true;
        case BAD_INPUT -> input = true;
      }
    }
    if (internal) return Main.INTERNAL;
    if (tool) return Main.TOOL_MISSING;
    if (usage) return Main.USAGE;
    return input ? Main.BAD_INPUT : Main.OK;
  }
}
