package org.shadeweaver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;

/**
 * The links a tree leaves implicit (AST paper, section 7.2) are warnings that print the pinned
 * arrow or binding saying the intent, errors under strict; the suggested fix weaves without them;
 * computation no output reads is not emitted, nor its uniforms. The five failures of issue 12.
 */
class AmbiguityTest {
  private static final Weaver WEAVER = new Weaver(Fixtures.standard());

  private static WeaveResult weave(String tree) {
    return WEAVER.weave(WeaveRequest.of("t.tree", tree));
  }

  private static List<Diagnostic> ambiguities(WeaveResult r) {
    return r.diagnostics().stream().filter(d -> d.code().isAmbiguity()).toList();
  }

  /** The one ambiguity warning of {@code code}, which must hold {@code fix}. */
  private static Diagnostic warned(WeaveResult r, DiagnosticCode code, String fix) {
    List<Diagnostic> found = r.diagnostics().stream().filter(d -> d.code() == code).toList();
    assertEquals(1, found.size(), () -> Fixtures.messages(r.diagnostics()));
    Diagnostic d = found.get(0);
    assertFalse(d.isError(), d.format());
    assertTrue(d.message().contains(fix), () -> d.format() + "\nshould suggest: " + fix);
    return d;
  }

  /** The tree with the suggested fix weaves with no ambiguity warning at all. */
  private static void fixed(String tree) {
    WeaveResult r = weave(tree);
    assertTrue(r.succeeded(), () -> Fixtures.messages(r.diagnostics()));
    assertEquals(List.of(), ambiguities(r), () -> Fixtures.messages(r.diagnostics()));
  }

  @Test
  void anUnpinnedLightArrowIntoSpecularTakesTheLightVectorForTheViewVector() {
    String tree =
        """
        node light    = LightVector
        node specular = BlinnSpecular
        node lit      = Illuminate
        light -> specular -> lit
        """;
    WeaveResult r = weave(tree);
    assertTrue(r.succeeded());
    Diagnostic d = warned(r, DiagnosticCode.WEAVE_SHARED_OUTPUT, "light -> specular.toLight");
    assertTrue(d.message().contains("'incoming' would read its default 'vIncoming_w'"), d.format());
    assertEquals(4, d.position().line());
    // What the warning says happened: the view vector is the light vector.
    assertEquals(
        r.program().node("specular").input("toLight").producer(),
        r.program().node("specular").input("incoming").producer());
    fixed(tree.replace("light -> specular -> lit", "light -> specular.toLight\nspecular -> lit"));
  }

  @Test
  void ofTwoParentsOfferingOneTypeTheFirstArrowWinsAndTheSecondIsUnused() {
    String tree =
        """
        node key     = LightVector
        node fill    = LightVector
        node diffuse = Lambert
        node lit     = Illuminate
        key -> diffuse
        fill -> diffuse
        diffuse -> lit
        """;
    WeaveResult r = weave(tree);
    assertTrue(r.succeeded());
    warned(r, DiagnosticCode.WEAVE_ORDER_DECIDED, "key -> diffuse.toLight");
    Diagnostic unused = warned(r, DiagnosticCode.WEAVE_UNUSED_PARENT, "fill -> diffuse.toLight");
    assertTrue(unused.message().contains("'fill' is left out"), unused.format());
    assertEquals(6, unused.position().line());
    assertEquals(null, r.program().node("fill"), "the unused parent is not emitted");
    fixed(
        tree.replace("key -> diffuse\nfill -> diffuse\n", "key -> diffuse.toLight\noutput lit\n"));
  }

  @Test
  void addRgbWithOneParentTakesItForBothInputs() {
    String tree =
        """
        node light   = LightVector
        node diffuse = Lambert
        node sum     = AddRgb
        node lit     = Illuminate
        light -> diffuse -> sum -> lit
        """;
    WeaveResult r = weave(tree);
    Diagnostic d = warned(r, DiagnosticCode.WEAVE_SHARED_OUTPUT, "diffuse -> sum.rgbA");
    assertTrue(d.message().contains("diffuse -> sum.rgbA and diffuse -> sum.rgbB"), d.format());
    // Both pinned: the doubling is meant, and said.
    fixed(tree.replace("diffuse -> sum", "diffuse -> sum.rgbA\ndiffuse -> sum.rgbB\nsum"));
  }

  @Test
  void aThirdParentIntoAddRgbIsDroppedAndNeitherComputedNorDeclared() {
    String tree =
        """
        node light    = LightVector
        node diffuse  = Lambert
        node specular = BlinnSpecular
        node extra    = Fresnel
        node scale    = ScaleRgb
        node sum      = AddRgb
        node lit      = Illuminate
        light -> diffuse -> sum
        light -> specular.toLight
        specular -> sum
        extra -> scale -> sum
        sum -> lit
        """;
    WeaveResult r = weave(tree);
    assertTrue(r.succeeded(), () -> Fixtures.messages(r.diagnostics()));
    Diagnostic d = warned(r, DiagnosticCode.WEAVE_UNUSED_PARENT, "scale -> sum.rgbA");
    assertTrue(d.message().contains("'scale' is left out"), d.format());
    assertEquals(11, d.position().line());
    assertEquals(null, r.program().node("scale"));
    assertEquals(null, r.program().node("extra"), "what only the dropped parent reads goes too");
    assertFalse(r.glsl().contains("ScaleRgb"), r.glsl());
    assertFalse(r.glsl().contains("Fresnel"), r.glsl());
    assertFalse(r.glsl().contains("uniform VEC3_RGB rgb;"), "no uniform for the dropped parent");
    assertFalse(r.glsl().contains("fresBias"), "no uniform of what only it read");
    assertTrue(
        r.diagnostics().stream().noneMatch(x -> x.code() == DiagnosticCode.WEAVE_NEW_UNIFORM),
        "the dropped parent is not matched, so it introduces nothing");
  }

  @Test
  void oneDefaultUniformReadByTwoNodesOfOneAtomSuggestsABindingPerNode() {
    String tree =
        """
        node key     = LightVector
        node keyDiff = Lambert
        node fill    = LightVector
        node fillDiff = Lambert(diffuseColor = diffuseColor)
        node sum     = AddRgb
        node lit     = Illuminate
        key -> keyDiff.toLight
        fill -> fillDiff.toLight
        keyDiff -> sum.rgbA
        fillDiff -> sum.rgbB
        sum -> lit
        """;
    WeaveResult r = weave(tree);
    Diagnostic d =
        warned(
            r,
            DiagnosticCode.WEAVE_SHARED_DEFAULT,
            "node fill = LightVector(lightPos_w = fillLightPos_w)");
    assertTrue(d.message().contains("'key', 'fill'"), d.format());
    assertTrue(d.message().contains("(lightPos_w = lightPos_w)"), "or to share it");
    fixed(
        tree.replace(
            "node fill    = LightVector", "node fill = LightVector(lightPos_w = fillPos)"));
  }

  @Test
  void aPlainArrowOverridesAPinnedOutputOfTheSameParent() {
    String tree =
        """
        node light   = LightVector
        node diffuse = Lambert
        node lit     = Illuminate
        light.toLight -> diffuse
        light -> diffuse
        diffuse -> lit
        """;
    WeaveResult r = weave(tree);
    Diagnostic d = warned(r, DiagnosticCode.WEAVE_PIN_OVERRIDDEN, "light.toLight -> diffuse");
    assertEquals(4, d.position().line());
    fixed(tree.replace("light -> diffuse\n", ""));
  }

  @Test
  void strictMakesEveryAmbiguityAnErrorAndWeavesNothing() {
    String tree =
        "node light = LightVector\nnode sum = AddRgb\nnode d = Lambert\nlight -> d -> sum\n";
    WeaveResult lenient = weave(tree);
    assertTrue(lenient.succeeded());
    WeaveResult strict = WEAVER.weave(WeaveRequest.of("t.tree", tree).withStrict(true));
    assertFalse(strict.succeeded());
    List<Diagnostic> errors = strict.diagnostics().stream().filter(Diagnostic::isError).toList();
    assertEquals(1, errors.size(), () -> Fixtures.messages(strict.diagnostics()));
    assertEquals(DiagnosticCode.WEAVE_SHARED_OUTPUT, errors.get(0).code());
    assertTrue(errors.get(0).message().contains("d -> sum.rgbA"));
  }

  @Test
  void theGalleryPinsWhatItMeans() {
    String blinnPhong =
        """
        node light    = LightVector
        node diffuse  = Lambert
        node specular = BlinnSpecular
        node sum      = AddRgb
        node lit      = Illuminate
        light -> diffuse -> sum
        light -> specular.toLight
        specular -> sum -> lit
        """;
    fixed(blinnPhong);
    fixed(WeaverTest.BUMPY_GLASS);
  }
}
