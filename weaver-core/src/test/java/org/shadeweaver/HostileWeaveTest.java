package org.shadeweaver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Position;
import org.shadeweaver.tree.Arrow;
import org.shadeweaver.tree.Endpoint;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeNode;
import org.shadeweaver.validate.GlslangValidator;

/**
 * Inputs a hostile user tried, end to end through the library: each once hung, failed silently, put
 * tree text into code, or made the weaver blame itself (glslang rejecting its output) for bad
 * input. Each now weaves legal GLSL or fails with a positioned error.
 */
class HostileWeaveTest {
  private static final GlslangValidator GLSLANG = new GlslangValidator();

  private static void assertValid(WeaveResult r, Profile p) {
    assertTrue(r.succeeded(), () -> Fixtures.messages(r.diagnostics()));
    GlslangValidator.Result check = GLSLANG.validate(r.glsl(), p);
    assertTrue(check.accepted(), () -> check.output() + "\n" + r.glsl());
  }

  private static List<DiagnosticCode> errorCodes(List<Diagnostic> diagnostics) {
    return diagnostics.stream().filter(Diagnostic::isError).map(Diagnostic::code).toList();
  }

  @Test
  void aTreeThatIsOneCycleFailsWithAPositionedError() {
    WeaveResult r =
        Fixtures.weave(
            Fixtures.standard(), "node a = Modulate\nnode b = Modulate\na -> b\nb -> a\n");
    assertFalse(r.succeeded());
    assertEquals(List.of(DiagnosticCode.TREE_CYCLE), errorCodes(r.diagnostics()));
    assertEquals(3, r.errors().get(0).position().line());
  }

  @Test
  void aTreeBuiltInCodeThatIsOneCycleFailsWithAnError() {
    Position at = Position.synthetic("code");
    ShadeTree tree =
        new ShadeTree(
            "c",
            "<code>",
            List.of(new TreeNode("a", "Modulate", at), new TreeNode("b", "Modulate", at)),
            List.of(
                new Arrow(new Endpoint("a", null, at), new Endpoint("b", null, at)),
                new Arrow(new Endpoint("b", null, at), new Endpoint("a", null, at))),
            List.of(),
            null);
    WeaveResult r = new Weaver(Fixtures.standard()).weave(WeaveRequest.of(tree));
    assertEquals(List.of(DiagnosticCode.TREE_CYCLE), errorCodes(r.diagnostics()));
  }

  @Test
  void aResultWithoutGlslAlwaysSaysWhy() {
    WeaveResult r = new WeaveResult(null, null, null, null, null, List.of());
    assertEquals(List.of(DiagnosticCode.INTERNAL_ERROR), errorCodes(r.diagnostics()));
  }

  /** Ports the renamer could never free once: it appended suffixes to a reserved stem for ever. */
  @Test
  void portsWithReservedNamesAreRenamedAndTheWeaveEnds() {
    AtomLibrary library =
        Fixtures.library(
            """
        !!! START Odd
        !!! @param gl_tint:VEC4_RGB
        !!! @param fragColor:FLOAT = gain
        !!! @param my__scale:FLOAT
        !!! @uniform gain:FLOAT
        !!! @return gl_out:VEC4_RGB
        gl_out = gl_tint * fragColor * my__scale;
        !!! END Odd
        """);
    for (Profile p : Profile.all()) {
      WeaveResult r =
          assertTimeoutPreemptively(
              Duration.ofSeconds(10),
              () ->
                  new Weaver(library)
                      .weave(
                          WeaveRequest.of(
                                  "odd.tree",
                                  "node e = CubeMap\nnode o = Odd\nnode q = Odd\ne -> o -> q\n")
                              .withProfile(p)));
      assertValid(r, p);
    }
  }

  /** A doc ending in a backslash continued its comment and swallowed the next statement. */
  @Test
  void aDocEndingInABackslashCannotSwallowTheNextLine() {
    AtomLibrary library =
        Fixtures.library(
            """
        !!! START Slash
        !!! @doc Paths end in \\
        !!! @param c:VEC4_RGB
        !!! @return d:VEC4_RGB
        d = c;
        !!! END Slash
        """);
    WeaveResult r =
        new Weaver(library)
            .weave(
                WeaveRequest.of("s.tree", "node e = CubeMap\nnode s = Slash\ne -> s\n")
                    .withProfile(Profile.VULKAN));
    assertValid(r, Profile.VULKAN);
    assertTrue(r.glsl().contains("    // Paths end in \\.\n"), r.glsl());
  }

  /** A tree's own text only ever lands in comments, and cannot end one. */
  @Test
  void treeTextCannotBecomeCode() {
    String[] trees = {
      "shader \"Glass\r#define max min\"\nnode e = CubeMap\n",
      "shader \"Glass\u000c#define max min\"\nnode e = CubeMap\n",
      "node e = CubeMap\nfeature \"F\u2028#define max min\" { e }\n",
      "node e = CubeMap\nfeature \"F\\\r#define max min\" { e }\n",
    };
    for (String tree : trees) {
      WeaveResult r = Fixtures.weave(Fixtures.standard(), tree);
      assertFalse(r.succeeded(), tree);
      for (Diagnostic e : r.errors()) assertTrue(e.position().line() >= 1, e.format());
    }
    WeaveResult path =
        new Weaver(Fixtures.standard())
            .weave(WeaveRequest.of("x\n#define max min\n.tree", "node e = CubeMap\n"));
    assertEquals(List.of(DiagnosticCode.TREE_UNSAFE_TEXT), errorCodes(path.diagnostics()));
    assertFalse(path.errors().get(0).headline().contains("\n"), path.errors().get(0).headline());
  }

  @Test
  void namesThatGlslangWouldRejectAreErrorsAtLoad() {
    String[] atoms = {
      "!!! @uniform if:FLOAT", "!!! @uniform gl_Gain:FLOAT", "!!! @uniform a__b:FLOAT",
      "!!! @uniform FLOAT:FLOAT", "!!! @uniform VEC3_RGB:FLOAT", "!!! @uniform fragColor:FLOAT",
      "!!! @uniform VertexUniforms:FLOAT", "!!! @varying main:FLOAT", "!!! @param vec3:FLOAT",
      "!!! @uniform max:FLOAT",
    };
    for (String line : atoms) {
      AtomLibrary.Loaded loaded =
          Fixtures.withAtoms(
              true,
              "!!! START Named\n"
                  + line
                  + "\n!!! @return c:VEC4_RGB\nc = vec4(max(0.5, 1.0));\n!!! END Named\n");
      assertEquals(
          List.of(DiagnosticCode.ATOM_RESERVED_NAME), errorCodes(loaded.diagnostics()), line);
      Diagnostic e = loaded.diagnostics().get(0);
      assertEquals("test1.atom:2", e.position().path() + ":" + e.position().line(), e.format());
    }
  }

  @Test
  void theStandardLibrarysTanHidesNothingAnyBodyCalls() {
    assertFalse(AtomLibrary.standard().hasErrors());
    AtomLibrary.Loaded calls =
        Fixtures.withAtoms(
            true,
            """
        !!! START Tangent
        !!! @param x:FLOAT
        !!! @return c:VEC4_RGB
        c = vec4(tan(x));
        !!! END Tangent
        """);
    assertEquals(List.of(DiagnosticCode.ATOM_RESERVED_NAME), errorCodes(calls.diagnostics()));
    assertEquals(
        "test1.atom",
        calls.diagnostics().get(0).position().path(),
        "reported at the user's atom, not in the standard library");
  }

  @Test
  void aFragmentTreeCannotReadMeshAttributes() {
    AtomLibrary.Loaded loaded =
        Fixtures.withAtoms(
            true,
            """
        !!! START Flat
        !!! @param p:VEC3_O_PNT = aPosition
        !!! @return c:VEC4_RGB
        c = vec4(p, 1.0);
        !!! END Flat
        """);
    assertEquals(List.of(DiagnosticCode.ATOM_WRONG_STAGE), errorCodes(loaded.diagnostics()));
    WeaveResult r =
        Fixtures.weave(Fixtures.standard(), "node l = Lambert\nnode p = VertexPosition\np -> l\n");
    assertEquals(List.of(DiagnosticCode.TREE_WRONG_STAGE), errorCodes(r.diagnostics()));
  }

  @Test
  void aTypeWithAStrayCharacterIsAnErrorNotADocumentation() {
    AtomLibrary.Loaded loaded =
        Fixtures.withAtoms(
            true,
            """
        !!! START Tinted
        !!! @param tint:VEC3#RGB = diffuseColor
        !!! @return c:VEC4_RGB
        c = vec4(tint, 1.0);
        !!! END Tinted
        """);
    assertEquals(List.of(DiagnosticCode.ATOM_BAD_DECLARATION), errorCodes(loaded.diagnostics()));
    Diagnostic e = loaded.diagnostics().get(0);
    assertEquals(
        "test1.atom:2:21: error[A004]: unexpected '#' in the type of 'tint': a type is"
            + " letters, digits, '_' and '$', and a doc follows it after a blank",
        e.headline());
  }
}
