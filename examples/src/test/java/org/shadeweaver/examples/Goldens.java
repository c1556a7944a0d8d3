package org.shadeweaver.examples;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

/**
 * Golden files: an example folder {@code NAME/} with {@code NAME.tree} has its woven fragment and
 * vertex shaders per profile in {@code NAME/golden/NAME.PROFILE.frag} and {@code .vert}. Run with
 * {@code -Dweaver.update=true} to rewrite them; the run still fails and lists what it rewrote, so a
 * rewrite is never silent.
 */
final class Goldens {
  /** Tests run from the repository root (see the pom), so this is {@code examples}. */
  static final Path EXAMPLES = Path.of("examples");

  static final boolean UPDATE = Boolean.getBoolean("weaver.update");

  private Goldens() {}

  /** Every example tree: a folder holding a tree named after it. */
  static List<Path> trees() throws IOException {
    List<Path> out = new ArrayList<>();
    try (Stream<Path> dirs = Files.list(EXAMPLES)) {
      for (Path dir : dirs.filter(Files::isDirectory).sorted().toList()) {
        Path tree = dir.resolve(dir.getFileName() + ".tree");
        if (Files.isRegularFile(tree)) out.add(tree);
      }
    }
    return out;
  }

  static Path golden(Path tree, String profile) {
    return golden(tree, profile, "frag");
  }

  /** The golden of one stage: {@code frag} or {@code vert}. */
  static Path golden(Path tree, String profile, String stage) {
    String name = tree.getFileName().toString().replaceFirst("\\.tree$", "");
    return tree.getParent().resolve("golden").resolve(name + "." + profile + "." + stage);
  }

  /** Path relative to the repository root, as users type it. */
  static String shown(Path p) {
    return p.normalize().toString().replace('\\', '/');
  }

  /** Compares, or rewrites under the switch; returns a failure message or null. */
  static String check(Path golden, String actual) throws IOException {
    String expected =
        Files.exists(golden) ? Files.readString(golden, StandardCharsets.UTF_8) : null;
    if (actual.equals(expected)) return null;
    if (UPDATE) {
      Files.createDirectories(golden.getParent());
      Files.writeString(golden, actual, StandardCharsets.UTF_8);
      return "rewrote "
          + shown(golden)
          + " (-Dweaver.update=true); review the change and commit it"
          + " with a message saying why";
    }
    if (expected == null) {
      return "missing golden "
          + shown(golden)
          + "; create it with -Dweaver.update=true and review it";
    }
    return shown(golden) + " differs from the woven output:\n" + diff(expected, actual);
  }

  /** A short line diff: the first differing lines with some context. */
  static String diff(String expected, String actual) {
    List<String> a = expected.lines().toList();
    List<String> b = actual.lines().toList();
    int first = 0;
    while (first < a.size() && first < b.size() && a.get(first).equals(b.get(first))) first++;
    int endA = a.size() - 1;
    int endB = b.size() - 1;
    while (endA >= first && endB >= first && a.get(endA).equals(b.get(endB))) {
      endA--;
      endB--;
    }
    StringBuilder out = new StringBuilder("@@ line " + (first + 1) + " @@\n");
    for (int i = Math.max(0, first - 2); i < first; i++)
      out.append("  ").append(a.get(i)).append('\n');
    for (int i = first; i <= endA && i < first + 30; i++)
      out.append("- ").append(a.get(i)).append('\n');
    for (int i = first; i <= endB && i < first + 30; i++)
      out.append("+ ").append(b.get(i)).append('\n');
    return out.toString();
  }
}
