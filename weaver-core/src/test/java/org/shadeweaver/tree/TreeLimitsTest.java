package org.shadeweaver.tree;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Limits;
import org.shadeweaver.source.SourceFile;

/**
 * Trees that once took minutes and gigabytes, or overflowed the stack, now stop at a {@link Limits}
 * entry with a positioned error, quickly.
 */
class TreeLimitsTest {
  @TempDir Path dir;
  private final Diagnostics diagnostics = new Diagnostics();

  private ShadeTree parse(String name) throws IOException {
    Path file = dir.resolve(name);
    return new TreeParser(diagnostics).parse(SourceFile.read(file, diagnostics));
  }

  private void write(String name, String text) throws IOException {
    Files.writeString(dir.resolve(name), text);
  }

  private List<DiagnosticCode> errorCodes() {
    return diagnostics.list().stream().filter(Diagnostic::isError).map(Diagnostic::code).toList();
  }

  @Test
  void filesImportingEachOtherTwiceAreParsedOnceEach() throws IOException {
    // f0 imports f1 twice, f1 imports f2 twice, ...: 2^40 copies of f40's node if expanded naively.
    int levels = 40;
    for (int i = 0; i < levels; i++) {
      write(
          "f" + i + ".tree",
          "import \"f" + (i + 1) + ".tree\" as a\nimport \"f" + (i + 1) + ".tree\" as b\n");
    }
    write("f" + levels + ".tree", "node n = CubeMap\n");
    assertTimeoutPreemptively(Duration.ofSeconds(20), () -> parse("f0.tree"));
    List<DiagnosticCode> codes = errorCodes();
    assertTrue(
        codes.contains(DiagnosticCode.LIMIT_IMPORT_DEPTH)
            || codes.contains(DiagnosticCode.LIMIT_NODES),
        codes.toString());
  }

  @Test
  void aDiamondOfImportsWithinTheLimitsIsExpandedInFull() throws IOException {
    // 2^12 = 4096 copies of one node: each file parsed once, every copy kept.
    for (int i = 0; i < 12; i++) {
      write(
          "d" + i + ".tree",
          "import \"d" + (i + 1) + ".tree\" as a\nimport \"d" + (i + 1) + ".tree\" as b\n");
    }
    write("d12.tree", "node n = CubeMap\n");
    ShadeTree t = parse("d0.tree");
    assertEquals(List.of(), errorCodes());
    assertEquals(4096, t.nodes().size());
  }

  @Test
  void aDeepImportChainStopsAtTheDepthLimitWithoutOverflowingTheStack() throws IOException {
    int files = 5000;
    for (int i = 0; i < files; i++)
      write("c" + i + ".tree", "import \"c" + (i + 1) + ".tree\" as p\n");
    write("c" + files + ".tree", "node n = CubeMap\n");
    parse("c0.tree");
    Diagnostic e =
        diagnostics.list().stream()
            .filter(d -> d.code() == DiagnosticCode.LIMIT_IMPORT_DEPTH)
            .findFirst()
            .orElseThrow();
    assertTrue(e.position().path().endsWith("c" + Limits.MAX_IMPORT_DEPTH + ".tree"), e.headline());
    assertEquals(1, e.position().line());
  }

  @Test
  void oneTreeImportsAtMostTheLimitOfFiles() throws IOException {
    StringBuilder main = new StringBuilder();
    for (int i = 0; i <= Limits.MAX_IMPORTED_FILES; i++) {
      write("e" + i + ".tree", "node n = CubeMap\n");
      main.append("import \"e").append(i).append(".tree\" as p").append(i).append('\n');
    }
    write("main.tree", main.toString());
    ShadeTree t = parse("main.tree");
    assertEquals(List.of(DiagnosticCode.LIMIT_IMPORTED_FILES), errorCodes());
    assertEquals(Limits.MAX_IMPORTED_FILES + 1, diagnostics.list().get(0).position().line());
    assertEquals(Limits.MAX_IMPORTED_FILES, t.nodes().size());
  }

  @Test
  void nodesBeyondTheLimitAreReportedOnceAndLeftOut() {
    StringBuilder text = new StringBuilder();
    for (int i = 0; i <= Limits.MAX_NODES + 10; i++)
      text.append("node n").append(i).append(" = CubeMap\n");
    ShadeTree t = new TreeParser(diagnostics).parse(new SourceFile("big.tree", text.toString()));
    assertEquals(List.of(DiagnosticCode.LIMIT_NODES), errorCodes());
    assertEquals(Limits.MAX_NODES + 1, diagnostics.list().get(0).position().line());
    assertEquals(Limits.MAX_NODES, t.nodes().size());
  }

  @Test
  void arrowsBeyondTheLimitAreReportedOnceAndLeftOut() {
    String chain = String.join(" -> ", java.util.Collections.nCopies(1000, "a"));
    StringBuilder text = new StringBuilder("node a = CubeMap\n");
    for (int i = 0; i < Limits.MAX_ARROWS / 999 + 2; i++) text.append(chain).append('\n');
    ShadeTree t = new TreeParser(diagnostics).parse(new SourceFile("arrows.tree", text.toString()));
    assertEquals(List.of(DiagnosticCode.LIMIT_ARROWS), errorCodes());
    assertTrue(t.arrows().size() <= Limits.MAX_ARROWS);
  }

  @Test
  void featuresStopAtTheirLimits() {
    StringBuilder text = new StringBuilder("node e = CubeMap\n");
    for (int i = 0; i <= Limits.MAX_FEATURES; i++)
      text.append("feature \"f").append(i).append("\" { e }\n");
    text.append("feature \"").append("n".repeat(Limits.MAX_FEATURE_NAME + 1)).append("\" { e }\n");
    ShadeTree t =
        new TreeParser(diagnostics).parse(new SourceFile("features.tree", text.toString()));
    assertEquals(
        List.of(DiagnosticCode.LIMIT_FEATURES, DiagnosticCode.LIMIT_FEATURES), errorCodes());
    assertEquals(Limits.MAX_FEATURES + 2, diagnostics.list().get(0).position().line());
    assertEquals(Limits.MAX_FEATURES, t.features().size());
  }

  @Test
  void featureMembersStopAtTheirLimit() {
    StringBuilder text = new StringBuilder("node e = CubeMap\nfeature \"f\" {\n");
    String line = "e ".repeat(1000) + "\n";
    for (int i = 0; i <= Limits.MAX_FEATURE_MEMBERS / 1000; i++) text.append(line);
    text.append("}\n");
    ShadeTree t =
        new TreeParser(diagnostics).parse(new SourceFile("members.tree", text.toString()));
    assertEquals(List.of(DiagnosticCode.LIMIT_FEATURES), errorCodes());
    assertEquals(Limits.MAX_FEATURE_MEMBERS, t.features().get(0).nodes().size());
  }

  @Test
  void theBodiesATreeWeavesAreBoundedBeforeWeaving() {
    String big = ("x = x + 1.0; // " + "y".repeat(9_000) + "\n").repeat(110);
    var library =
        org.shadeweaver.Fixtures.library(
            "!!! START Big\n!!! @param x:VEC4_RGB\n"
                + "!!! @return y:VEC4_RGB\n"
                + big
                + "y = x;\n!!! END Big\n");
    StringBuilder text = new StringBuilder("node e = CubeMap\n");
    for (int i = 0; i < 70; i++) text.append("node b").append(i).append(" = Big\n");
    for (int i = 0; i < 70; i++)
      text.append(i == 0 ? "e" : "b" + (i - 1)).append(" -> b").append(i).append('\n');
    ShadeTree t = new TreeParser(diagnostics).parse(new SourceFile("big.tree", text.toString()));
    TreeChecker.checkAtoms(t, library, diagnostics);
    assertEquals(List.of(DiagnosticCode.LIMIT_WOVEN_SIZE), errorCodes());
  }

  @Test
  void manyMergesCostLittle() {
    StringBuilder text = new StringBuilder();
    int n = 20_000;
    for (int i = 0; i < n; i++) text.append("node n").append(i).append(" = CubeMap\n");
    for (int i = 1; i < n; i++)
      text.append("n").append(i - 1).append(" -> n").append(i).append('\n');
    for (int i = 1; i < n; i++) text.append("merge n0 n").append(i).append('\n');
    ShadeTree t =
        assertTimeoutPreemptively(
            Duration.ofSeconds(10),
            () ->
                new TreeParser(diagnostics).parse(new SourceFile("merges.tree", text.toString())));
    assertEquals(List.of(), errorCodes());
    assertEquals(1, t.nodes().size());
    assertEquals(1, t.arrows().size(), "every arrow became n0 -> n0, kept once");
  }

  @Test
  void importsTogetherHoldAtMostTheFileLimit() throws IOException {
    String big = "# " + "x".repeat(9_000) + "\n";
    String text = big.repeat(Limits.MAX_FILE_BYTES / big.length() / 2 + 1) + "node n = CubeMap\n";
    write("half1.tree", text);
    write("half2.tree", text);
    write("main.tree", "import \"half1.tree\" as a\nimport \"half2.tree\" as b\n");
    ShadeTree t = parse("main.tree");
    assertEquals(List.of(DiagnosticCode.LIMIT_FILE_SIZE), errorCodes());
    assertEquals(2, diagnostics.list().get(0).position().line());
    assertEquals(1, t.nodes().size());
  }

  @Test
  void aHugeTreeFileIsRefusedBeforeItIsRead() throws IOException {
    Path file = dir.resolve("huge.tree");
    Files.write(file, new byte[Limits.MAX_FILE_BYTES + 1]);
    assertEquals(null, SourceFile.read(file, diagnostics));
    assertEquals(List.of(DiagnosticCode.LIMIT_FILE_SIZE), errorCodes());
  }

  @Test
  void aLongLineRefusesItsFile() {
    ShadeTree t =
        new TreeParser(diagnostics)
            .parse(
                new SourceFile(
                    "long.tree",
                    "node a = CubeMap\nfeature \"f\" { "
                        + "a ".repeat(Limits.MAX_LINE_LENGTH)
                        + "}\n"));
    assertEquals(List.of(DiagnosticCode.LIMIT_LINE_LENGTH), errorCodes());
    assertEquals(0, t.nodes().size(), "nothing of the file is read");
  }

  @Test
  void aDottedNameOfThousandsOfPartsResolvesInLinearTime() {
    String dotted = String.join(".", java.util.Collections.nCopies(4_000, "a"));
    StringBuilder text = new StringBuilder("node a = CubeMap\n");
    for (int i = 0; i < 300; i++) text.append(dotted).append(" -> a\n");
    assertTimeoutPreemptively(
        Duration.ofSeconds(10),
        () -> new TreeParser(diagnostics).parse(new SourceFile("dots.tree", text.toString())));
  }
}
