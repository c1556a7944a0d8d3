package org.shadeweaver.source;

/** A place in a source file: 1-based line and column, as editors and CI annotators count them. */
public record Position(String path, int line, int column) {
  public Position {
    if (path == null) throw new IllegalArgumentException("path is null");
    if (line < 0 || column < 0) throw new IllegalArgumentException("negative position");
  }

  /** A position for things built in code rather than read from a file. */
  public static Position synthetic(String what) {
    return new Position("<" + what + ">", 0, 0);
  }

  @Override
  public String toString() {
    String shown = Diagnostic.printable(path, false);
    return line == 0 ? shown : shown + ":" + line + ":" + column;
  }
}
