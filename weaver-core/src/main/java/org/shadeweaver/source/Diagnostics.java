package org.shadeweaver.source;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;

/**
 * Collects diagnostics across phases instead of throwing, so a user sees every problem in one run.
 * Knows the source files by path so it can quote the offending line.
 */
public final class Diagnostics {
  private final List<Diagnostic> list = new ArrayList<>();
  private final Map<String, SourceFile> sources = new ConcurrentHashMap<>();

  /** Registers a file so diagnostics positioned in it can quote its lines. */
  public void register(SourceFile file) {
    sources.put(file.path(), file);
  }

  public void error(DiagnosticCode code, Position position, String message) {
    add(Severity.ERROR, code, position, message);
  }

  public void warning(DiagnosticCode code, Position position, String message) {
    add(Severity.WARNING, code, position, message);
  }

  public void add(Severity severity, DiagnosticCode code, Position position, String message) {
    SourceFile file = sources.get(position.path());
    String line = file == null ? "" : file.line(position.line());
    list.add(new Diagnostic(severity, code, position, message, line));
  }

  public void addAll(List<Diagnostic> diagnostics) {
    list.addAll(diagnostics);
  }

  public boolean hasErrors() {
    for (Diagnostic d : list) if (d.isError()) return true;
    return false;
  }

  public int errorCount() {
    int n = 0;
    for (Diagnostic d : list) if (d.isError()) n++;
    return n;
  }

  public List<Diagnostic> list() {
    return List.copyOf(list);
  }
}
