package org.shadeweaver.emit;

import java.util.List;
import org.shadeweaver.source.SourceLine;

/**
 * Where the lines of one woven shader came from. The writer copies atom and routine bodies line for
 * line (renaming changes identifiers, never lines), so each copied line maps to the line of the
 * file it was written in; every other line is the weaver's own and maps to nothing. Validation uses
 * it to report an error glslang finds in a body where the atom's author wrote it.
 *
 * @param spans the copied bodies, in the order of the text
 */
public record SourceMap(List<Span> spans) {
  /** A shader with no copied lines. */
  public static final SourceMap EMPTY = new SourceMap(List.of());

  /**
   * One body: woven lines {@code firstLine} onwards, one for each of {@code lines}.
   *
   * @param firstLine the woven line (1-based) the body's first line is
   * @param lines the file lines, in order
   */
  public record Span(int firstLine, List<SourceLine> lines) {
    /**
     * Copies the lines.
     *
     * @param firstLine the woven line (1-based) the body's first line is
     * @param lines the file lines, in order
     */
    public Span {
      lines = List.copyOf(lines);
    }
  }

  /**
   * Copies the spans.
   *
   * @param spans the copied bodies, in the order of the text
   */
  public SourceMap {
    spans = List.copyOf(spans);
  }

  /**
   * The file line a woven line was copied from.
   *
   * @param line a line of the woven text, 1-based
   * @return the file line, or null for a line the weaver wrote
   */
  public SourceLine origin(int line) {
    int low = 0;
    int high = spans.size() - 1;
    while (low <= high) {
      int mid = (low + high) >>> 1;
      Span s = spans.get(mid);
      if (line < s.firstLine()) high = mid - 1;
      else if (line >= s.firstLine() + s.lines().size()) low = mid + 1;
      else return s.lines().get(line - s.firstLine());
    }
    return null;
  }
}
