package org.shadeweaver.atoms;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.shadeweaver.Fixtures;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;

class AtomParserTest {
  private final Diagnostics diagnostics = new Diagnostics();

  private AtomParser.Parsed parse(String text) {
    return new AtomParser(Fixtures.standard().types(), diagnostics)
        .parse(new SourceFile("t.atom", text));
  }

  private List<DiagnosticCode> codes() {
    return diagnostics.list().stream().map(Diagnostic::code).toList();
  }

  @Test
  void listingOneOfThePaperParses() {
    AtomParser.Parsed p =
        parse(
            """
        !!! START CubeMapping
        !!! @uniform environmentMap:TEX3D
        !!! @param cubeTexCoord:VEC3_W_VEC_
        !!! @param cubeMap:TEX3D = environmentMap
        !!! @return outColor:VEC3_RGB
        outColor = textureCube(cubeMap, cubeTexCoord);
        !!! END CubeMapping
        """);
    assertEquals(List.of(DiagnosticCode.TYPE_ALIAS, DiagnosticCode.TYPE_ALIAS), codes());
    Atom a = p.atoms().get(0);
    assertEquals("CubeMapping", a.name());
    assertEquals("VEC3_W_VEC", a.params().get(0).type().toString());
    assertEquals("environmentMap", a.params().get(1).defaultGlobal());
    assertEquals("TEXCUBE", a.params().get(1).type().toString());
    assertEquals(GlobalKind.UNIFORM, a.globals().get(0).kind());
    assertEquals("outColor = textureCube(cubeMap, cubeTexCoord);", a.body());
    assertEquals(1, a.position().line());
  }

  @Test
  void everyDirectiveIsRead() {
    AtomParser.Parsed p =
        parse(
            """
        //!!! START Everything
        //!!! @doc First line.
        //!!! @doc Second line.
        //!!! @stage vertex
        //!!! @attribute aPos:VEC3_O_PNT mesh position
        //!!! @varying vTex:VEC2_TEX interpolated
        //!!! @uniform k:FLOAT a constant
        //!!! @routine helper
        //!!! @struct Light
        //!!! @multi-aspect
        //!!! @unscoped
        //!!! @param x:FLOAT = k  the input
        //!!! @return y:FLOAT   the output
          // body comment kept
        \ty = helper(x);\s\s
        //!!! END Everything
        """);
    assertTrue(diagnostics.list().isEmpty(), diagnostics.list().toString());
    Atom a = p.atoms().get(0);
    assertEquals(List.of("First line.", "Second line."), a.docs());
    assertEquals(Stage.VERTEX, a.stage());
    assertEquals(
        List.of(GlobalKind.ATTRIBUTE, GlobalKind.VARYING, GlobalKind.UNIFORM),
        a.globals().stream().map(Global::kind).toList());
    assertEquals("mesh position", a.globals().get(0).doc());
    assertEquals(List.of("helper"), a.routines());
    assertEquals(List.of("Light"), a.structs());
    assertTrue(a.multiAspect());
    assertTrue(a.unscoped());
    assertEquals("the input", a.params().get(0).doc());
    assertEquals("the output", a.returns().get(0).doc());
    assertEquals("  // body comment kept\n\ty = helper(x);  ", a.body(), "body kept byte for byte");
    assertFalse(a.isCoercion());
  }

  @Test
  void coercionsCarryACostAndResets() {
    AtomParser.Parsed p =
        parse(
            """
        !!! START Scale
        !!! @coercion cost=2
        !!! @resets length
        !!! @param v:VEC3_W_VEC
        !!! @return w:VEC3_E_VEC
        w = 2.0 * v;
        !!! END Scale
        """);
    Atom a = p.atoms().get(0);
    assertTrue(a.isCoercion());
    assertEquals(2, a.cost());
    assertEquals(Set.of("length"), a.resets());
  }

  @Test
  void routinesAndStructsAreBlocksOfTheirOwn() {
    AtomParser.Parsed p =
        parse(
            """
        !!! STARTSTRUCT Light
        struct Light { vec3 position; };
        !!! ENDSTRUCT Light
        !!! STARTROUTINE shade
        !!! @struct Light
        float shade(Light l) { return 1.0; }
        !!! ENDROUTINE shade
        """);
    assertTrue(diagnostics.list().isEmpty(), diagnostics.list().toString());
    assertEquals(2, p.routines().size());
    assertTrue(p.routines().get(0).isStruct());
    assertEquals(List.of("Light"), p.routines().get(1).structs());
  }

  @Test
  void aMissingEndIsReportedAtTheStartAndParsingGoesOn() {
    AtomParser.Parsed p =
        parse(
            """
        !!! START A
        !!! @return a:FLOAT
        a = 1.0;
        !!! START B
        !!! @return b:FLOAT
        b = 2.0;
        !!! END B
        """);
    assertEquals(List.of(DiagnosticCode.ATOM_UNTERMINATED), codes());
    assertEquals(1, diagnostics.list().get(0).position().line());
    assertEquals(List.of("B"), p.atoms().stream().map(Atom::name).toList());
  }

  @Test
  void anUnclosedBlockAtTheEndOfTheFile() {
    parse("!!! START A\n!!! @return a:FLOAT\n");
    assertEquals(List.of(DiagnosticCode.ATOM_UNTERMINATED), codes());
    assertTrue(diagnostics.list().get(0).message().contains("END A"));
  }

  @Test
  void mismatchedEndsAndStrayDeclarations() {
    parse(
        """
        !!! @param x:FLOAT
        !!! START A
        !!! @return a:FLOAT
        !!! END B
        !!! END C
        """);
    assertEquals(
        List.of(
            DiagnosticCode.ATOM_OUTSIDE_BLOCK,
            DiagnosticCode.ATOM_MISMATCHED_END,
            DiagnosticCode.ATOM_MISMATCHED_END),
        codes());
  }

  @Test
  void badDeclarationsArePositionedOnTheirLine() {
    parse(
        """
        !!! START A
        !!! @param 3x:FLOAT
        !!! @param y FLOAT
        !!! @return z:VEC3_W_WHAT
        !!! @frobnicate
        !!! @coercion cost=cheap
        !!! @stage geometry
        !!! @return w:TEX2D
        !!! @param y:FLOAT
        !!! @param y:FLOAT
        !!! END A
        """);
    assertEquals(
        List.of(
            DiagnosticCode.ATOM_BAD_DECLARATION,
            DiagnosticCode.ATOM_BAD_DECLARATION,
            DiagnosticCode.TYPE_UNKNOWN_CODE,
            DiagnosticCode.ATOM_UNKNOWN_DIRECTIVE,
            DiagnosticCode.ATOM_BAD_COERCION,
            DiagnosticCode.ATOM_BAD_DECLARATION,
            DiagnosticCode.ATOM_DUPLICATE_PORT,
            DiagnosticCode.ATOM_OPAQUE_RETURN),
        codes());
    assertEquals(
        List.of(2, 3, 4, 5, 6, 7, 10, 8),
        diagnostics.list().stream().map(d -> d.position().line()).toList());
    assertEquals(22, diagnostics.list().get(2).position().column(), "at the unknown code");
  }

  @Test
  void aCoercionHasOneParamAndOneReturn() {
    parse(
        """
        !!! START Bad
        !!! @coercion cost=1
        !!! @param a:FLOAT
        !!! @param b:FLOAT
        !!! @return c:FLOAT
        !!! END Bad
        !!! START BadReset
        !!! @coercion cost=1
        !!! @resets colour
        !!! @param a:VEC3
        !!! @return c:VEC3_U
        !!! END BadReset
        """);
    assertEquals(
        List.of(DiagnosticCode.ATOM_BAD_COERCION, DiagnosticCode.ATOM_BAD_COERCION), codes());
  }

  @Test
  void aReturnNeedsAStorageType() {
    parse("!!! START A\n!!! @return a:VEC_W\n!!! END A\n");
    assertEquals(List.of(DiagnosticCode.ATOM_NO_STORAGE), codes());
  }

  @Test
  void emptyAndDeclarationFreeFilesAreErrors() {
    parse("");
    parse("// just a comment\nvoid main() {}\n");
    assertEquals(List.of(DiagnosticCode.FILE_EMPTY, DiagnosticCode.FILE_EMPTY), codes());
  }

  @Test
  void atomNamesMayBeSymbols() {
    AtomParser.Parsed p =
        parse(
            "!!! START 1-x\n!!! @param x:FLOAT\n!!! @return y:FLOAT\ny = 1.0 - x;\n!!! END 1-x\n");
    assertEquals("1-x", p.atoms().get(0).name());
    assertNull(p.atoms().get(0).param("nope"));
  }
}
