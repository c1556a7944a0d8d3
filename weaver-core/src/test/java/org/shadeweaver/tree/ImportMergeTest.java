package org.shadeweaver.tree;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;

class ImportMergeTest {
  @TempDir Path dir;
  private final Diagnostics diagnostics = new Diagnostics();

  private ShadeTree parse(String name, String text) throws IOException {
    Path file = dir.resolve(name);
    Files.createDirectories(file.getParent());
    Files.writeString(file, text);
    return new TreeParser(diagnostics).parse(new SourceFile(file.toString(), text));
  }

  private void write(String name, String text) throws IOException {
    Path file = dir.resolve(name);
    Files.createDirectories(file.getParent());
    Files.writeString(file, text);
  }

  private List<DiagnosticCode> codes() {
    return diagnostics.list().stream().map(Diagnostic::code).toList();
  }

  @Test
  void anImportBringsNodesArrowsAndFeaturesUnderItsPrefix() throws IOException {
    write(
        "effects/refl.tree",
        """
        shader "ignored"
        node r = Reflect
        node e = CubeMap
        r -> e
        feature "Reflection" { r e }
        output e
        """);
    ShadeTree t =
        parse(
            "main.tree",
            """
        import "effects/refl.tree" as refl
        node n = NormalMap
        n -> refl.r
        refl.e.colorFromEvt -> out.vTmp4
        node out = Modulate
        """);
    assertEquals(List.of(), diagnostics.list());
    assertEquals(
        List.of("refl.r", "refl.e", "n", "out"), t.nodes().stream().map(TreeNode::id).toList());
    assertEquals("main", t.name(), "the imported shader name is ignored");
    assertNull(t.output());
    assertEquals("refl.r", t.arrows().get(0).from().node());
    assertEquals("refl.e", t.arrows().get(0).to().node());
    assertEquals("refl.r", t.arrows().get(1).to().node());
    assertEquals("refl.e", t.arrows().get(2).from().node());
    assertEquals("colorFromEvt", t.arrows().get(2).from().port());
    assertEquals(
        List.of("refl.r", "refl.e"),
        t.features().get(0).nodes().stream().map(Endpoint::node).toList());
    assertTrue(
        t.nodes().get(0).position().path().endsWith("refl.tree"),
        "positions stay in the imported file");
  }

  @Test
  void importsResolveRelativeToTheImportingFileAndNest() throws IOException {
    write("lib/inner.tree", "node x = \"1-x\"\n");
    write("lib/outer.tree", "import \"inner.tree\" as in\nnode f = Fresnel\nf -> in.x\n");
    ShadeTree t = parse("a/b/main.tree", "import \"../../lib/outer.tree\" as o\n");
    assertEquals(List.of(), diagnostics.list());
    assertEquals(List.of("o.in.x", "o.f"), t.nodes().stream().map(TreeNode::id).toList());
    assertEquals("o.in.x", t.arrows().get(0).to().node());
  }

  @Test
  void importCyclesAndMissingFilesArePositionedAtTheImport() throws IOException {
    write("a.tree", "import \"b.tree\" as b\nnode x = Fresnel\n");
    write("b.tree", "node y = Fresnel\nimport \"a.tree\" as a\n");
    parse("a.tree", "import \"b.tree\" as b\nnode x = Fresnel\n");
    parse(
        "c.tree",
        "node z = Fresnel\nimport \"nowhere.tree\" as n\nimport \"b.tree\" as z2\nimport \"b.tree\" as z2\n");
    List<Diagnostic> list = diagnostics.list();
    assertEquals(
        List.of(
            DiagnosticCode.TREE_IMPORT_CYCLE,
            DiagnosticCode.TREE_IMPORT_MISSING,
            DiagnosticCode.TREE_IMPORT_CYCLE,
            DiagnosticCode.TREE_DUPLICATE_STATEMENT),
        codes());
    assertTrue(list.get(0).message().contains("a.tree -> b.tree -> a.tree"), list.get(0).message());
    assertEquals(2, list.get(0).position().line());
    assertTrue(list.get(0).position().path().endsWith("b.tree"));
    assertEquals(2, list.get(1).position().line());
    assertEquals(8, list.get(1).position().column());
  }

  @Test
  void mergeMakesOneNodeWithTheUnionOfArrowsAndFeatures() throws IOException {
    ShadeTree t =
        parse(
            "m.tree",
            """
        node f1 = Fresnel
        node f2 = Fresnel
        node m1 = Modulate
        node i = "1-x"
        f1 -> m1
        f2 -> i
        feature "A" { f1 m1 }
        feature "B" { f2 i }
        merge f1 f2
        """);
    assertEquals(List.of(), diagnostics.list());
    assertEquals(List.of("f1", "m1", "i"), t.nodes().stream().map(TreeNode::id).toList());
    assertEquals("f1", t.arrows().get(1).from().node());
    assertEquals(
        List.of("f1", "i"), t.features().get(1).nodes().stream().map(Endpoint::node).toList());
  }

  @Test
  void mergingDifferentAtomsOrUnknownNodesIsAnError() throws IOException {
    parse("m.tree", "node f = Fresnel\nnode c = CubeMap\nmerge f c\nmerge f ghost\nmerge f\n");
    assertEquals(
        List.of(
            DiagnosticCode.TREE_SYNTAX,
            DiagnosticCode.TREE_MERGE_MISMATCH,
            DiagnosticCode.TREE_UNKNOWN_NODE),
        codes());
    assertEquals(3, diagnostics.list().get(1).position().line());
    assertEquals(9, diagnostics.list().get(1).position().column());
  }
}
