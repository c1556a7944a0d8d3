package org.shadeweaver.cli;

import java.io.PrintStream;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import picocli.CommandLine;

/**
 * The {@code weaver} command. Parses arguments, calls the library, prints, and returns an exit
 * code; no weaving logic lives here.
 *
 * <p>Exit codes: 0 success, 1 bad input, 2 bad usage, 3 internal error (including glslang rejecting
 * woven output: the weaver promises legal code), 4 a required external tool is missing. {@link
 * Report#exitCode} derives them from the category of each diagnostic's code.
 */
public final class Main {
  /** Exit code: success (warnings may have been printed). */
  public static final int OK = 0;

  /** Exit code: bad input, a tree, atom or scene file; or a golden mismatch. */
  public static final int BAD_INPUT = 1;

  /** Exit code: bad usage, such as an unknown option or an output that would overwrite an input. */
  public static final int USAGE = 2;

  /** Exit code: an internal error, a weaver bug. */
  public static final int INTERNAL = 3;

  /** Exit code: a required external tool is missing. */
  public static final int TOOL_MISSING = 4;

  private Main() {}

  /**
   * Runs the command line and exits with its code, printing UTF-8 whatever the platform's charset.
   *
   * @param args the command line, such as {@code weave tree.tree --validate}
   */
  public static void main(String[] args) {
    PrintStream out = new PrintStream(System.out, true, StandardCharsets.UTF_8);
    PrintStream err = new PrintStream(System.err, true, StandardCharsets.UTF_8);
    System.exit(run(args, out, err));
  }

  /**
   * Runs the command in-process (the CLI transcript tests call this).
   *
   * @param args the command line
   * @param out where results go (the shader, the catalogue)
   * @param err where diagnostics and usage messages go
   * @return the exit code
   */
  public static int run(String[] args, PrintStream out, PrintStream err) {
    CommandLine cli = new CommandLine(new WeaverCommand(out, err));
    // picocli builds each command's model from its annotations by reflection, a noticeable part of
    // a cold start, so a line that names a subcommand gets only that one; any other line (help,
    // --version, a misspelt name) gets all of them, so help and errors still list every one.
    Class<?> named = args.length > 0 ? WeaverCommand.SUBCOMMANDS.get(args[0]) : null;
    for (Class<?> c : WeaverCommand.SUBCOMMANDS.values()) {
      if (named == null || c == named) cli.addSubcommand(c);
    }
    cli.setOut(new PrintWriter(out, true));
    cli.setErr(new PrintWriter(err, true));
    cli.setParameterExceptionHandler(
        (e, a) -> {
          err.println("weaver: " + e.getMessage());
          e.getCommandLine().usage(err);
          return USAGE;
        });
    cli.setExecutionExceptionHandler((e, commandLine, parseResult) -> internalError(e, err));
    try {
      return cli.execute(args);
    } catch (StackOverflowError | OutOfMemoryError e) {
      return internalError(e, err);
    }
  }

  /** An exception (or an exhausted stack or heap) escaped a command: a bug, never bad input. */
  private static int internalError(Throwable e, PrintStream err) {
    err.println("weaver: " + e);
    StackTraceElement[] frames = e.getStackTrace();
    for (int i = 0; i < Math.min(frames.length, 40); i++) err.println("    at " + frames[i]);
    err.println(Report.BUG);
    return INTERNAL;
  }
}
