package org.shadeweaver.source;

/**
 * The sizes the weaver accepts, each checked before the work it bounds is done and reported as a
 * positioned error ({@code L} codes), so that no input can make it run for minutes, exhaust memory,
 * overflow the stack or print gigabytes. The README's "Limits" section states the same numbers;
 * {@code LimitsTest} exercises each one.
 */
public final class Limits {
  /** Bytes in one file (a tree, an import, an atom file, a registry): 16 MiB. */
  public static final int MAX_FILE_BYTES = 16 * 1024 * 1024;

  /** Characters in one line of any file the weaver parses. */
  public static final int MAX_LINE_LENGTH = 10_000;

  /**
   * Nodes in one tree, its imports included (the synthetic benchmark's largest tree has this many).
   */
  public static final int MAX_NODES = 100_000;

  /** Arrows in one tree, its imports included. */
  public static final int MAX_ARROWS = 1_000_000;

  /** Features in one tree, its imports included (a node's comment lists its features). */
  public static final int MAX_FEATURES = 1_000;

  /** Feature members in one tree, its imports included. */
  public static final int MAX_FEATURE_MEMBERS = 100_000;

  /** Characters of a feature's name, written into the comment of every node of the feature. */
  public static final int MAX_FEATURE_NAME = 200;

  /**
   * Characters of the atom bodies a tree's nodes weave, together, checked before weaving: each node
   * copies its atom's body (the 100,000-node benchmark tree weaves 15 Mi characters).
   */
  public static final int MAX_WOVEN_BODIES = 64 * 1024 * 1024;

  /** Imports nested inside one another, from the tree being woven. */
  public static final int MAX_IMPORT_DEPTH = 32;

  /** Distinct files one tree imports, directly or not; each is read and parsed once. */
  public static final int MAX_IMPORTED_FILES = 256;

  /** Diagnostics one run reports; the rest are counted in one last "N more" diagnostic. */
  public static final int MAX_DIAGNOSTICS = 100;

  /** Characters of a source line quoted under a diagnostic, around its column. */
  public static final int MAX_QUOTED_LINE = 160;

  /** Characters of one word (a name, a path) a diagnostic's message shows; longer ones are cut. */
  public static final int MAX_MESSAGE_WORD = 200;

  /** Characters of a diagnostic's whole message; a longer one keeps its start and end. */
  public static final int MAX_MESSAGE = 800;

  private Limits() {}

  /**
   * Reports the first line of {@code file} longer than {@link #MAX_LINE_LENGTH}, with how many
   * there are; returns false when there is one, so the caller parses nothing of the file.
   *
   * @param file the file to check
   * @param diagnostics where the long line is reported
   * @return true when no line is too long
   */
  public static boolean checkLines(SourceFile file, Diagnostics diagnostics) {
    int first = 0;
    int count = 0;
    for (int n = 1; n <= file.lines().size(); n++) {
      if (file.line(n).length() > MAX_LINE_LENGTH) {
        if (first == 0) first = n;
        count++;
      }
    }
    if (count == 0) return true;
    diagnostics.error(
        DiagnosticCode.LIMIT_LINE_LENGTH,
        file.at(first, MAX_LINE_LENGTH + 1),
        "line "
            + first
            + " is "
            + file.line(first).length()
            + " characters long"
            + (count > 1 ? " (and " + (count - 1) + " more lines are too long)" : "")
            + "; the limit is "
            + MAX_LINE_LENGTH
            + " characters a line, so nothing of this file is read");
    return false;
  }
}
