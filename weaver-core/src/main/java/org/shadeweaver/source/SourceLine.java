package org.shadeweaver.source;

/**
 * One line of a file the weaver read, with where it is: an atom body keeps one for each of its
 * lines, so an error glslang finds in a woven shader can be reported where the user wrote it.
 *
 * @param position the line, at column 1
 * @param text the line as the file has it
 */
public record SourceLine(Position position, String text) {
  /**
   * Checks that the line is complete.
   *
   * @param position the line, at column 1
   * @param text the line as the file has it
   */
  public SourceLine {
    if (position == null || text == null) throw new IllegalArgumentException("incomplete line");
  }
}
