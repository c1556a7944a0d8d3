package org.shadeweaver.render;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * Finds the built harness: the system property {@code weaver.render}, else {@code
 * render-tests/harness/build/weaver-render}, else builds it with CMake into {@code
 * target/harness-build}. Fails (never skips) when it cannot.
 */
final class Harness {
  private Harness() {}

  static synchronized Path executable() throws IOException, InterruptedException {
    String property = System.getProperty("weaver.render");
    if (property != null) return Path.of(property);
    Path root = Path.of("").toAbsolutePath();
    while (root != null && !Files.isDirectory(root.resolve("render-tests/harness"))) {
      root = root.getParent();
    }
    if (root == null) throw new IllegalStateException("no render-tests/harness above the tests");
    Path built = root.resolve("render-tests/harness/build/weaver-render");
    if (Files.isExecutable(built)) return built;
    Path dir = root.resolve("render-tests/target/harness-build");
    Path local = dir.resolve("weaver-render");
    if (Files.isExecutable(local)) return local;
    run(
        List.of(
            "cmake", "-S", root.resolve("render-tests/harness").toString(), "-B", dir.toString()));
    run(List.of("cmake", "--build", dir.toString(), "-j", "--target", "weaver-render"));
    if (!Files.isExecutable(local)) throw new IllegalStateException("cmake made no " + local);
    return local;
  }

  private static void run(List<String> command) throws IOException, InterruptedException {
    Process p = new ProcessBuilder(command).inheritIO().start();
    if (!p.waitFor(600, TimeUnit.SECONDS) || p.exitValue() != 0) {
      throw new IllegalStateException("failed: " + String.join(" ", command));
    }
  }
}
