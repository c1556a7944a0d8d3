package org.shadeweaver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;

/**
 * Every malformed input in {@code src/test/resources/bad-input} gives exactly the errors written in
 * it ({@code # expect-error: CODE} above the offending line; {@code expectations.txt} for files
 * that cannot hold a comment), and no shader.
 */
class BadInputTest {
  static final Path FOLDER = Path.of("src/test/resources/bad-input");

  /** Expected "CODE@line" entries of one file. */
  static List<String> expected(Path file) throws IOException {
    List<String> out = new ArrayList<>();
    String name = file.getFileName().toString();
    for (String line : Files.readAllLines(FOLDER.resolve("expectations.txt"))) {
      String[] w = line.trim().split("\\s+");
      if (w.length == 3 && w[0].equals(name)) out.add(w[1] + "@" + w[2]);
    }
    byte[] bytes = Files.readAllBytes(file);
    if (!out.isEmpty()) return out;
    List<String> lines = new String(bytes, StandardCharsets.UTF_8).lines().toList();
    for (int i = 0; i < lines.size(); i++) {
      String l = lines.get(i);
      int at = l.indexOf("expect-error:");
      if (at < 0) continue;
      String code = l.substring(at + "expect-error:".length()).trim();
      int target = i + 1;
      while (target < lines.size() && lines.get(target).contains("expect-error:")) target++;
      out.add(code + "@" + (target + 1));
    }
    return out;
  }

  static List<Path> inputs() throws IOException {
    try (Stream<Path> files = Files.list(FOLDER)) {
      return files
          .filter(p -> !p.getFileName().toString().equals("expectations.txt"))
          .filter(Files::isRegularFile)
          .sorted()
          .toList();
    }
  }

  @TestFactory
  Stream<DynamicTest> eachBadInputGivesItsDiagnostics() throws IOException {
    return inputs().stream()
        .map(
            file ->
                DynamicTest.dynamicTest(
                    file.getFileName().toString(),
                    () -> {
                      List<String> want = expected(file);
                      assertFalse(want.isEmpty(), "no expectation written for " + file);
                      List<Diagnostic> got;
                      if (file.toString().endsWith(".tree")) {
                        WeaveResult r =
                            new Weaver(Fixtures.standard()).weave(WeaveRequest.of(file));
                        assertNull(r.glsl(), "no GLSL for bad input");
                        assertFalse(r.succeeded());
                        got = r.diagnostics();
                      } else {
                        Diagnostics d = new Diagnostics();
                        SourceFile source = SourceFile.read(file, d);
                        List<SourceFile> files = source == null ? List.of() : List.of(source);
                        AtomLibrary.Loaded loaded = AtomLibrary.fromSources(List.of(), files, true);
                        got = new ArrayList<>(d.list());
                        got.addAll(loaded.diagnostics());
                      }
                      List<String> errors =
                          got.stream()
                              .filter(Diagnostic::isError)
                              .map(e -> e.code().code() + "@" + e.position().line())
                              .sorted()
                              .toList();
                      assertEquals(
                          want.stream().sorted().toList(), errors, () -> Fixtures.messages(got));
                      for (Diagnostic e : got) {
                        assertTrue(
                            e.headline().startsWith(file.toString() + ":")
                                || e.position().path().startsWith("classpath:"),
                            "positioned in the file: " + e.headline());
                        assertTrue(e.format().length() < 2_000, "short: " + e.format().length());
                      }
                    }));
  }
}
