package org.shadeweaver.tree;

import java.nio.file.Path;
import java.util.List;
import org.shadeweaver.source.DiagnosticCode;

/**
 * Where the files named by a tree's {@code import} statements may come from. The default, {@link
 * #relative()}, is the weaver's behaviour from the start: a name is resolved against the importing
 * file's folder, and may lead anywhere. {@link #searching} adds folders to look in (the command
 * line's {@code --include}); {@link #confined} is for a tool that weaves trees it did not write:
 * every import must lie inside one of the given roots, links followed, and a refusal never says
 * whether a file outside them exists. Whatever the policy, only {@code .tree} files are imported,
 * so no other kind of file is parsed as a tree and quoted in diagnostics.
 */
public interface ImportPolicy {
  /**
   * Finds the file an import statement names: {@code importingFile} is the file holding the
   * statement, {@code name} the quoted name.
   *
   * @param importingFile the file holding the statement
   * @param name the quoted name
   * @return the file to read, or a refusal
   */
  Resolution resolve(Path importingFile, String name);

  /**
   * The file to read, or why there is none: a refusal's code and its message.
   *
   * @param file the file to read, or null when refused
   * @param refusal {@link DiagnosticCode#TREE_IMPORT_MISSING} or {@link
   *     DiagnosticCode#TREE_IMPORT_DENIED}, or null when found
   * @param reason the refusal's message, or null when found
   */
  record Resolution(Path file, DiagnosticCode refusal, String reason) {
    /**
     * Checks that there is either a file or a refusal, never both.
     *
     * @param file the file to read, or null when refused
     * @param refusal {@link DiagnosticCode#TREE_IMPORT_MISSING} or {@link
     *     DiagnosticCode#TREE_IMPORT_DENIED}, or null when found
     * @param reason the refusal's message, or null when found
     */
    public Resolution {
      if ((file == null) == (refusal == null))
        throw new IllegalArgumentException("a file or a refusal");
    }

    /**
     * {@return a resolution that reads this file}
     *
     * @param file the file to read
     */
    public static Resolution found(Path file) {
      return new Resolution(file, null, null);
    }

    /**
     * No such file: {@code reason} says where the weaver looked.
     *
     * @param reason where the weaver looked
     * @return a {@link DiagnosticCode#TREE_IMPORT_MISSING} refusal
     */
    public static Resolution missing(String reason) {
      return new Resolution(null, DiagnosticCode.TREE_IMPORT_MISSING, reason);
    }

    /**
     * The policy does not allow the file.
     *
     * @param reason why the file is refused, naming no file outside the roots
     * @return a {@link DiagnosticCode#TREE_IMPORT_DENIED} refusal
     */
    public static Resolution denied(String reason) {
      return new Resolution(null, DiagnosticCode.TREE_IMPORT_DENIED, reason);
    }
  }

  /**
   * Relative to the importing file's folder (an absolute name as it is), anywhere on disk.
   *
   * @return the default policy
   */
  static ImportPolicy relative() {
    return new SearchPath(List.of(), List.of());
  }

  /**
   * Relative to the importing file's folder, else in each of {@code includes}, in order.
   *
   * @param includes folders to look in after the importing file's own
   * @return the policy
   */
  static ImportPolicy searching(List<Path> includes) {
    return new SearchPath(includes, List.of());
  }

  /**
   * As {@link #searching}, but a file is imported only when it lies inside one of {@code roots}
   * (compared after following links, so a link cannot lead out).
   *
   * @param roots the folders every import must lie inside; at least one
   * @param includes folders to look in after the importing file's own
   * @return the policy
   */
  static ImportPolicy confined(List<Path> roots, List<Path> includes) {
    if (roots.isEmpty()) throw new IllegalArgumentException("confined to no root at all");
    return new SearchPath(includes, roots);
  }
}
