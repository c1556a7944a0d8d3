package org.shadeweaver.source;

/**
 * A place in a source file: 1-based line and column, as editors and CI annotators count them.
 *
 * @param path the file's path as given, or {@code <what>} for a synthetic position
 * @param line the 1-based line, or 0 when there is none
 * @param column the 1-based column, or 0 when there is none
 */
public record Position(String path, int line, int column) {
  /**
   * Checks that the path is given and the numbers are not negative.
   *
   * @param path the file's path as given, or {@code <what>} for a synthetic position
   * @param line the 1-based line, or 0 when there is none
   * @param column the 1-based column, or 0 when there is none
   */
  public Position {
    if (path == null) throw new IllegalArgumentException("path is null");
    if (line < 0 || column < 0) throw new IllegalArgumentException("negative position");
  }

  /**
   * A position for things built in code rather than read from a file.
   *
   * @param what what built the thing, shown in angle brackets
   * @return a position with no line
   */
  public static Position synthetic(String what) {
    return new Position("<" + what + ">", 0, 0);
  }

  @Override
  public String toString() {
    String shown = Diagnostic.printable(path, false);
    return line == 0 ? shown : shown + ":" + line + ":" + column;
  }
}
