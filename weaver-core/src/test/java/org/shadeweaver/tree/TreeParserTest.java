package org.shadeweaver.tree;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.shadeweaver.Fixtures;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;

class TreeParserTest {
  private final Diagnostics diagnostics = new Diagnostics();

  private ShadeTree parse(String text) {
    return new TreeParser(diagnostics).parse(new SourceFile("t.tree", text));
  }

  private List<DiagnosticCode> codes() {
    return diagnostics.list().stream().map(Diagnostic::code).toList();
  }

  @Test
  void everyStatement() {
    ShadeTree t =
        parse(
            """
        # a comment
        shader "Two \\"quoted\\" words"   # trailing comment
        node f = Fresnel
        node i = "1-x"
        node m = Modulate
        f.fresnelRatio -> i.x
        f -> m
        i -> m
        feature "Both" {
          f
          i m }
        feature "One" { f }
        output m
        """);
    assertEquals(List.of(), diagnostics.list());
    assertEquals("Two \"quoted\" words", t.name());
    assertEquals(
        List.of("Fresnel", "1-x", "Modulate"), t.nodes().stream().map(TreeNode::atom).toList());
    assertEquals(3, t.arrows().size());
    assertEquals("fresnelRatio", t.arrows().get(0).from().port());
    assertEquals("x", t.arrows().get(0).to().port());
    assertNull(t.arrows().get(1).to().port());
    assertEquals(
        List.of("f", "i", "m"), t.features().get(0).nodes().stream().map(Endpoint::node).toList());
    assertEquals("m", t.output().node());
    assertEquals(6, t.arrows().get(0).from().position().line());
    assertEquals(1, t.arrows().get(0).from().position().column());
  }

  @Test
  void chainsMakeOneArrowPerStep() {
    ShadeTree t = parse("node a = A\nnode b = B\nnode c = C\na -> b -> c\n");
    assertEquals(2, t.arrows().size());
    assertEquals("b", t.arrows().get(1).from().node());
  }

  @Test
  void theShaderNameDefaultsToTheFileName() {
    assertEquals("t", parse("node a = A\n").name());
  }

  @Test
  void syntaxErrorsAreReportedPerLineAndParsingGoesOn() {
    parse(
        """
        node = Fresnel
        node a Fresnel
        a ->
        feature Reflection { a }
        node b = Fresnel
        output
        a -> b.x -> c
        @@@
        """);
    assertEquals(
        List.of(
            DiagnosticCode.TREE_SYNTAX,
            DiagnosticCode.TREE_SYNTAX,
            DiagnosticCode.TREE_SYNTAX,
            DiagnosticCode.TREE_SYNTAX,
            DiagnosticCode.TREE_SYNTAX,
            DiagnosticCode.TREE_SYNTAX,
            DiagnosticCode.TREE_SYNTAX),
        codes());
    assertEquals(
        List.of(1, 2, 3, 4, 6, 7, 8),
        diagnostics.list().stream().map(d -> d.position().line()).sorted().toList());
    assertTrue(
        diagnostics.list().stream().anyMatch(d -> d.message().contains("pinned at the ends")));
  }

  @Test
  void anUnterminatedStringIsOneError() {
    parse("shader \"Bumpy glass\nnode a = A\n");
    assertEquals(List.of(DiagnosticCode.TREE_UNTERMINATED_STRING), codes());
    assertEquals(8, diagnostics.list().get(0).position().column());
  }

  @Test
  void duplicatesAreReportedWithTheFirstPlace() {
    parse("shader \"a\"\nshader \"b\"\nnode a = A\nnode a = B\noutput a\noutput a\n");
    assertEquals(
        List.of(
            DiagnosticCode.TREE_DUPLICATE_STATEMENT,
            DiagnosticCode.TREE_DUPLICATE_NODE,
            DiagnosticCode.TREE_DUPLICATE_STATEMENT),
        codes());
    assertTrue(
        diagnostics.list().get(1).message().contains("t.tree:3:6"),
        diagnostics.list().get(1).message());
  }

  @Test
  void emptyFilesAreErrors() {
    parse("");
    parse("# only a comment\n\n");
    assertEquals(List.of(DiagnosticCode.TREE_EMPTY, DiagnosticCode.TREE_EMPTY), codes());
  }

  @Test
  void aNodeMayBeNamedLikeAKeyword() {
    ShadeTree t = parse("node node = A\nnode output = B\nnode -> output\n");
    assertEquals(List.of(), diagnostics.list());
    assertEquals("node", t.arrows().get(0).from().node());
  }

  @Test
  void structureAndAtomChecks() {
    ShadeTree t =
        parse(
            """
        node a = Fresnel
        node b = Modulat
        node c = "1-x"
        a.nope -> c.y
        a -> zz
        feature "F" { a qq }
        """);
    Diagnostics d = new Diagnostics();
    TreeChecker.checkStructure(t, d);
    TreeChecker.checkAtoms(t, Fixtures.standard(), d);
    List<Diagnostic> list = d.list();
    assertEquals(
        List.of(
            DiagnosticCode.TREE_UNKNOWN_NODE,
            DiagnosticCode.TREE_UNKNOWN_NODE,
            DiagnosticCode.TREE_NO_OUTPUT,
            DiagnosticCode.TREE_UNKNOWN_ATOM,
            DiagnosticCode.TREE_UNKNOWN_PORT,
            DiagnosticCode.TREE_UNKNOWN_PORT),
        list.stream().map(Diagnostic::code).toList());
    assertTrue(list.get(3).message().contains("did you mean 'Modulate'"), list.get(3).message());
    assertTrue(list.get(4).message().contains("returns: fresnelRatio"), list.get(4).message());
    assertTrue(list.get(5).message().contains("params: x"), list.get(5).message());
  }

  @Test
  void theBuilderChecksStructure() {
    ShadeTree ok =
        ShadeTree.builder("t")
            .node("f", "Fresnel")
            .node("i", "1-x")
            .arrow("f.fresnelRatio", "i.x")
            .feature("F", "f", "i")
            .build();
    assertEquals("x", ok.arrows().get(0).to().port());
    IllegalArgumentException e =
        assertThrows(
            IllegalArgumentException.class,
            () -> ShadeTree.builder("t").node("f", "Fresnel").arrow("f", "g").build());
    assertTrue(e.getMessage().contains("unknown node 'g'"), e.getMessage());
  }
}
