package org.shadeweaver.tree;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.shadeweaver.Fixtures;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.SourceFile;

/** Structural problems that once passed silently, or failed without a word. */
class TreeCheckerTest {
  @TempDir Path dir;
  private final Diagnostics diagnostics = new Diagnostics();
  private final Position here = new Position("t.tree", 1, 1);

  private List<DiagnosticCode> check(ShadeTree tree) {
    TreeChecker.checkStructure(tree, diagnostics);
    TreeChecker.checkAtoms(tree, Fixtures.standard(), diagnostics);
    return diagnostics.list().stream().filter(Diagnostic::isError).map(Diagnostic::code).toList();
  }

  private ShadeTree parse(String text) {
    return new TreeParser(diagnostics).parse(new SourceFile("t.tree", text));
  }

  @Test
  void aCycleWithNoNodeFreeOfOutgoingArrowsIsReported() {
    assertEquals(
        List.of(DiagnosticCode.TREE_CYCLE),
        check(parse("node a = Modulate\nnode b = Modulate\n" + "a -> b\nb -> a\n")));
    assertEquals(
        "t.tree:3:1: error[T007]: the arrows make a cycle: 'a' -> 'b' -> 'a'",
        diagnostics.list().get(0).headline());
  }

  @Test
  void aCycleMadeByAnImportedFileIsReportedInThatFile() throws IOException {
    Files.writeString(
        dir.resolve("cycle.tree"), "node a = Modulate\nnode b = Modulate\na -> b\nb -> a\n");
    Path main = dir.resolve("main.tree");
    Files.writeString(main, "import \"cycle.tree\" as p\n");
    ShadeTree t = new TreeParser(diagnostics).parse(SourceFile.read(main, diagnostics));
    assertEquals(List.of(DiagnosticCode.TREE_CYCLE), check(t));
    assertEquals(
        dir.resolve("cycle.tree") + ":3:1", diagnostics.list().get(0).position().toString());
  }

  @Test
  void aCycleInATreeBuiltInCodeIsRefusedByTheBuilder() {
    IllegalArgumentException e =
        assertThrows(
            IllegalArgumentException.class,
            () ->
                ShadeTree.builder("t")
                    .node("a", "Modulate")
                    .node("b", "Modulate")
                    .arrow("a", "b", "a")
                    .build());
    assertTrue(e.getMessage().contains("cycle"), e.getMessage());
  }

  @Test
  void aSecondArrowPinnedToOneParamIsAnError() {
    assertEquals(
        List.of(DiagnosticCode.TREE_PINNED_TWICE),
        check(
            parse(
                "node f = Fresnel\nnode g = Fresnel\n"
                    + "node i = \"1-x\"\nf.fresnelRatio -> i.x\ng.fresnelRatio -> i.x\n")));
    assertEquals(5, diagnostics.list().get(0).position().line());
  }

  @Test
  void textThatWouldEndACommentIsRefusedInTreesBuiltInCode() {
    ShadeTree tree =
        new ShadeTree(
            "Glass\n#define max min",
            "x\r#define max min\n.tree",
            List.of(new TreeNode("e", "CubeMap", here), new TreeNode("m\u2028", "Modulate", here)),
            List.of(new Arrow(new Endpoint("m\u2028", null, here), new Endpoint("e", null, here))),
            List.of(new Feature("F\u0085#define x", List.of(new Endpoint("e", null, here)), here)),
            null);
    List<DiagnosticCode> codes = check(tree);
    assertEquals(
        4,
        codes.stream().filter(c -> c == DiagnosticCode.TREE_UNSAFE_TEXT).count(),
        codes.toString());
  }

  @Test
  void aVertexAtomCannotBeANodeOfATree() {
    assertEquals(
        List.of(DiagnosticCode.TREE_WRONG_STAGE), check(parse("node v = VertexPosition\n")));
  }

  @Test
  void anUnscopedAtomIsUsedOnce() {
    var library =
        Fixtures.library(
            """
        !!! START Open
        !!! @unscoped
        !!! @param c:VEC4_RGB
        !!! @return d:VEC4_RGB
        vec4 kept = c;
        d = kept;
        !!! END Open
        """);
    ShadeTree tree = parse("node e = CubeMap\nnode a = Open\nnode b = Open\ne -> a -> b\n");
    TreeChecker.checkStructure(tree, diagnostics);
    TreeChecker.checkAtoms(tree, library, diagnostics);
    assertEquals(
        List.of(DiagnosticCode.TREE_UNSCOPED_TWICE),
        diagnostics.list().stream().map(Diagnostic::code).toList());
    assertEquals(3, diagnostics.list().get(0).position().line());
  }

  @Test
  void thousandsOfUnknownNodesCostLittle() {
    StringBuilder text = new StringBuilder();
    for (int i = 0; i < 5_000; i++) text.append("node n").append(i).append(" = CubeMap\n");
    for (int i = 0; i < 5_000; i++)
      text.append("ghost").append(i).append(" -> n").append(i).append('\n');
    org.junit.jupiter.api.Assertions.assertTimeoutPreemptively(
        java.time.Duration.ofSeconds(10), () -> check(parse(text.toString())));
  }
}
