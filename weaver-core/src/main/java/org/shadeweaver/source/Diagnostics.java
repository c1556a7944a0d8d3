package org.shadeweaver.source;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.function.Supplier;

/**
 * Collects diagnostics across phases instead of throwing, so a user sees every problem in one run.
 * Knows the source files by path so it can quote the offending line. Keeps at most {@link
 * Limits#MAX_DIAGNOSTICS}; the rest are counted, and {@link #list()} ends with one diagnostic
 * saying how many were left out, positioned at the first of them.
 */
public final class Diagnostics {
  private final List<Diagnostic> list = new ArrayList<>();
  private final Map<String, SourceFile> sources = new ConcurrentHashMap<>();
  private final int limit;
  private int hiddenErrors;
  private int hiddenWarnings;
  private Position firstHidden;
  private boolean strict;

  /** Diagnostics that keep at most {@link Limits#MAX_DIAGNOSTICS}. */
  public Diagnostics() {
    this(Limits.MAX_DIAGNOSTICS);
  }

  /**
   * Diagnostics that keep at most {@code limit} (at least 1).
   *
   * @param limit how many diagnostics to keep; the rest are counted
   */
  public Diagnostics(int limit) {
    this.limit = Math.max(1, limit);
  }

  /**
   * Reports the ambiguity warnings ({@link DiagnosticCode#isAmbiguity}) as errors from now on:
   * {@code --strict}, for CI.
   *
   * @param strict whether ambiguity warnings are errors
   */
  public void setStrict(boolean strict) {
    this.strict = strict;
  }

  /**
   * Registers a file so diagnostics positioned in it can quote its lines.
   *
   * @param file a file read by a phase
   */
  public void register(SourceFile file) {
    sources.put(file.path(), file);
  }

  /**
   * Reports an error: the phase's result is not used, and the pipeline stops after the phase.
   *
   * @param code the stable code
   * @param position where the problem is
   * @param message what is wrong, in words
   */
  public void error(DiagnosticCode code, Position position, String message) {
    add(Severity.ERROR, code, position, message);
  }

  /**
   * Reports a warning: the weave goes on, and the warning is printed with its result.
   *
   * @param code the stable code
   * @param position where the problem is
   * @param message what is wrong, in words
   */
  public void warning(DiagnosticCode code, Position position, String message) {
    add(Severity.WARNING, code, position, message);
  }

  /**
   * Reports a diagnostic, quoting its line when its file is registered.
   *
   * @param severity an error or a warning
   * @param code the stable code
   * @param position where the problem is
   * @param message what is wrong, in words
   */
  public void add(Severity severity, DiagnosticCode code, Position position, String message) {
    add(severity, code, position, () -> message);
  }

  /**
   * Reports a warning whose message is built only when it is kept: a phase that may warn once per
   * arrow of a large tree (tens of thousands) does not build the messages past the limit.
   *
   * @param code the stable code
   * @param position where the problem is
   * @param message makes what is wrong, in words
   */
  public void warning(DiagnosticCode code, Position position, Supplier<String> message) {
    add(Severity.WARNING, code, position, message);
  }

  private void add(
      Severity severity, DiagnosticCode code, Position position, Supplier<String> message) {
    boolean madeError = strict && severity == Severity.WARNING && code.isAmbiguity();
    if (madeError) severity = Severity.ERROR;
    if (full(severity, position)) return;
    SourceFile file = sources.get(position.path());
    String line = file == null ? "" : file.line(position.line());
    String text = madeError ? message.get() + " (an error under --strict)" : message.get();
    list.add(new Diagnostic(severity, code, position, text, line));
  }

  /**
   * Keeps diagnostics another phase already made, such as an atom library's load diagnostics.
   *
   * @param diagnostics the diagnostics to keep, counted against the limit
   */
  public void addAll(List<Diagnostic> diagnostics) {
    for (Diagnostic d : diagnostics) {
      if (!full(d.severity(), d.position())) list.add(d);
    }
  }

  /** Counts a diagnostic instead of keeping it once the limit is reached. */
  private boolean full(Severity severity, Position position) {
    if (list.size() < limit) return false;
    if (firstHidden == null) firstHidden = position;
    if (severity == Severity.ERROR) hiddenErrors++;
    else hiddenWarnings++;
    return true;
  }

  /** {@return whether any error was reported, kept or not} */
  public boolean hasErrors() {
    if (hiddenErrors > 0) return true;
    for (Diagnostic d : list) if (d.isError()) return true;
    return false;
  }

  /**
   * Every error reported, kept or not.
   *
   * @return the number of errors
   */
  public int errorCount() {
    int n = hiddenErrors;
    for (Diagnostic d : list) if (d.isError()) n++;
    return n;
  }

  /**
   * The diagnostics kept, then, when some were left out, one that counts them.
   *
   * @return the diagnostics in the order reported
   */
  public List<Diagnostic> list() {
    if (firstHidden == null) return List.copyOf(list);
    List<Diagnostic> out = new ArrayList<>(list);
    out.add(
        new Diagnostic(
            hiddenErrors > 0 ? Severity.ERROR : Severity.WARNING,
            DiagnosticCode.LIMIT_DIAGNOSTICS,
            firstHidden,
            (hiddenErrors + hiddenWarnings)
                + " more diagnostics not shown ("
                + hiddenErrors
                + " errors, "
                + hiddenWarnings
                + " warnings), from here on; at most "
                + limit
                + " are reported a run",
            ""));
    return List.copyOf(out);
  }
}
