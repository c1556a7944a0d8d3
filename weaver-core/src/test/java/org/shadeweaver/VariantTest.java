package org.shadeweaver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.shadeweaver.atoms.AtomLibrary;

/** Atom variants (Name@variant) replace their atoms, node and coercion alike, only when asked. */
class VariantTest {
  private static final AtomLibrary LIB =
      Fixtures.library(
          """
      !!! START Glow
      !!! @param l:VEC3_U_W_VEC = lightDir_w
      !!! @uniform lightDir_w:VEC3_W_VEC
      !!! @return c:VEC4_RGB
      c = vec4(l, 1.0);
      !!! END Glow
      !!! START Glow@flat
      !!! @return c:VEC4_RGB
      c = vec4(1.0);
      !!! END Glow@flat
      !!! START NormalizeDirection@fast
      !!! @coercion cost=2
      !!! @param v:VEC3_VEC
      !!! @return vUnit:VEC3_U_VEC
      vUnit = v * inversesqrt(dot(v, v));
      !!! END NormalizeDirection@fast
      """);

  private static String weave(List<String> variants) {
    WeaveResult r =
        new Weaver(LIB).weave(WeaveRequest.of("t.tree", "node g = Glow\n").withVariants(variants));
    assertTrue(r.succeeded(), () -> Fixtures.messages(r.diagnostics()));
    return r.glsl();
  }

  @Test
  void withoutVariantsTheAtomsThemselvesAreUsed() {
    String glsl = weave(List.of());
    assertTrue(
        glsl.contains("// coercion NormalizeDirection: VEC3_W_VEC -> VEC3_U_W_VEC (cost 9)"), glsl);
    assertFalse(glsl.contains("@fast"));
  }

  @Test
  void aCoercionVariantReplacesItsCoercion() {
    String glsl = weave(List.of("fast"));
    assertTrue(
        glsl.contains("// coercion NormalizeDirection@fast: VEC3_W_VEC -> VEC3_U_W_VEC (cost 2)"),
        glsl);
    assertTrue(glsl.contains("inversesqrt(dot("));
  }

  @Test
  void aNodeVariantReplacesItsAtomAndTheFirstListedWins() {
    assertTrue(weave(List.of("flat", "fast")).contains("// Glow@flat, node 'g'"));
    assertFalse(weave(List.of("flat")).contains("lightDir_w"), "the variant reads no light");
    assertEquals(LIB.coercions().size(), LIB.coercions(List.of("fast")).size());
  }

  @Test
  void theStandardPerVertexVariantComputesTheLightVectorInTheVertexStage() {
    String tree = "node light = LightVector\nnode diffuse = Lambert\nlight -> diffuse\n";
    WeaveResult r =
        new Weaver(Fixtures.standard())
            .weave(
                WeaveRequest.of("t.tree", tree)
                    .withProfile(org.shadeweaver.emit.Profile.VULKAN)
                    .withVertexStage(true)
                    .withVariants(List.of("per-vertex")));
    assertTrue(r.succeeded(), () -> Fixtures.messages(r.diagnostics()));
    assertTrue(r.glsl().contains("// LightVector@per-vertex, node 'light'"), r.glsl());
    assertTrue(
        r.glsl().contains("// coercion NormalizeBoundedDirection: VEC3_BND_W_VEC -> VEC3_U_W_VEC"),
        "interpolation drops unit length: renormalized per pixel, zero-safe");
    assertTrue(r.vertex().glsl().contains("vToLight_w = normalize(lightPos_w - position_w);"));
    org.shadeweaver.validate.GlslangValidator g = new org.shadeweaver.validate.GlslangValidator();
    assertTrue(g.validate(r.glsl(), org.shadeweaver.emit.Profile.VULKAN).accepted());
    assertTrue(
        g.validate(
                r.vertex().glsl(),
                org.shadeweaver.emit.Profile.VULKAN,
                org.shadeweaver.atoms.Stage.VERTEX)
            .accepted());
  }

  @Test
  void skippingRenormalizationTrustsInterpolatedUnitVaryings() {
    String tree = "node light = LightVector\nnode diffuse = Lambert\nlight -> diffuse\n";
    WeaveResult r =
        new Weaver(Fixtures.standard())
            .weave(
                WeaveRequest.of("t.tree", tree)
                    .withVariants(List.of("per-vertex"))
                    .withRenormalizedVaryings(false));
    assertTrue(r.succeeded(), () -> Fixtures.messages(r.diagnostics()));
    assertFalse(r.glsl().contains("// coercion NormalizeBoundedDirection"), r.glsl());
    assertTrue(r.glsl().contains("varying VEC3_U_BND_W_VEC vToLight_w;"), r.glsl());
  }

  @Test
  void perVertexViewVectorsAreNormalizedPerVertexAndTrustedOnlyWhenAsked() {
    String tree = "node r = Reflect\nnode e = CubeMap\nr -> e\n";
    Weaver w = new Weaver(Fixtures.standard());
    WeaveResult renormalized =
        w.weave(
            WeaveRequest.of("t.tree", tree)
                .withVertexStage(true)
                .withVariants(List.of("per-vertex")));
    assertTrue(
        renormalized.vertex().glsl().contains("vIncoming_w = normalize(position_w - eyePos_w);"));
    assertTrue(
        renormalized
            .glsl()
            .contains("// coercion NormalizeBoundedDirection: VEC3_BND_W_VEC -> VEC3_U_W_VEC"));
    WeaveResult trusted =
        w.weave(
            WeaveRequest.of("t.tree", tree)
                .withVertexStage(true)
                .withVariants(List.of("per-vertex"))
                .withRenormalizedVaryings(false));
    assertFalse(trusted.glsl().contains("// coercion NormalizeBoundedDirection"), trusted.glsl());
    assertTrue(trusted.glsl().contains("varying VEC3_U_BND_W_VEC vIncoming_w;"), trusted.glsl());
    WeaveResult plain = w.weave(WeaveRequest.of("t.tree", tree).withRenormalizedVaryings(false));
    assertTrue(
        plain.glsl().contains("// coercion NormalizeNonzeroDirection"),
        "a non-unit varying is never trusted");
  }
}
