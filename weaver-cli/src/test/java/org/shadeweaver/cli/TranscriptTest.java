package org.shadeweaver.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;

/**
 * Each file in {@code src/test/resources/transcripts} is a command with its exit code, stdout and
 * stderr, compared whole. {@code -Dweaver.update=true} rewrites them and still fails.
 */
class TranscriptTest {
  static final Path FOLDER = Path.of("src/test/resources/transcripts");

  @TestFactory
  Stream<DynamicTest> transcripts() throws IOException {
    List<Path> files;
    try (Stream<Path> list = Files.list(FOLDER)) {
      files = list.filter(p -> p.toString().endsWith(".txt")).sorted().toList();
    }
    assertFalse(files.isEmpty());
    return files.stream()
        .map(
            file ->
                DynamicTest.dynamicTest(
                    file.getFileName().toString(),
                    () -> {
                      Transcript expected = Transcript.read(file);
                      Transcript actual = expected.run();
                      if (actual.format().equals(expected.format())) return;
                      if (Boolean.getBoolean("weaver.update")) {
                        Files.writeString(file, actual.format(), StandardCharsets.UTF_8);
                        fail(
                            "rewrote "
                                + file
                                + " (-Dweaver.update=true); review it and say why in the commit");
                      }
                      assertEquals(expected.format(), actual.format(), file.toString());
                    }));
  }

  @TestFactory
  Stream<DynamicTest> everyBadInputExitsOneWithDiagnosticsAndNoShader() throws IOException {
    Path bad = Path.of("../weaver-core/src/test/resources/bad-input");
    List<Path> files;
    try (Stream<Path> list = Files.list(bad)) {
      // Subfolders (atom-bodies/) hold inputs that load cleanly and fail only under glslang.
      files =
          list.filter(p -> !p.toString().endsWith(".txt"))
              .filter(Files::isRegularFile)
              .sorted()
              .toList();
    }
    return files.stream()
        .map(
            file ->
                DynamicTest.dynamicTest(
                    file.getFileName().toString(),
                    () -> {
                      List<String> args;
                      if (file.toString().endsWith(".tree")) {
                        args = List.of("weave", file.toString());
                      } else {
                        Path dir = Files.createTempDirectory("weaver-bad");
                        Files.copy(file, dir.resolve(file.getFileName()));
                        args = List.of("atoms", "--atoms", dir.toString());
                      }
                      Transcript t = new Transcript(args, java.util.Map.of(), -1, "", "").run();
                      assertEquals(Main.BAD_INPUT, t.exit(), t.stderr());
                      assertTrue(t.stdout().isEmpty(), "no output for bad input: " + t.stdout());
                      assertTrue(t.stderr().contains(": error["), t.stderr());
                      assertFalse(
                          t.stderr().contains("Exception")
                              || t.stderr().contains("\tat ")
                              || t.stderr().contains("    at org."),
                          "no stack trace: " + t.stderr());
                    }));
  }
}
