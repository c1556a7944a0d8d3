package org.shadeweaver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.validate.GlslangValidator;

class VertexStageTest {
  private static WeaveResult weave(AtomLibrary lib, String tree, Profile profile) {
    return new Weaver(lib)
        .weave(WeaveRequest.of("t.tree", tree).withProfile(profile).withVertexStage(true));
  }

  private static List<String> names(ShaderInterface_ i, ShaderVariable.Role role) {
    return i.withRole(role).stream().map(ShaderVariable::name).toList();
  }

  /** Shorthand so the helper above reads well. */
  private interface ShaderInterface_ {
    List<ShaderVariable> withRole(ShaderVariable.Role role);
  }

  @Test
  void onlyTheVaryingsTheFragmentStageReadsAreComputed() {
    WeaveResult r =
        weave(Fixtures.standard(), "node e = CubeMap\nnode r = Reflect\nr -> e\n", Profile.VULKAN);
    assertTrue(r.succeeded(), Fixtures.messages(r.diagnostics()));
    assertEquals(
        List.of("vIncoming_w", "nor"),
        names(r.shaderInterface()::withRole, ShaderVariable.Role.VARYING));
    assertEquals(
        List.of("vIncoming_w", "nor"),
        names(r.vertex().shaderInterface()::withRole, ShaderVariable.Role.VARYING));
    assertEquals(
        List.of("aPosition", "aNormal"),
        names(r.vertex().shaderInterface()::withRole, ShaderVariable.Role.ATTRIBUTE));
    String vert = r.vertex().glsl();
    assertFalse(vert.contains("aTexCoord"));
    assertTrue(vert.contains("layout(location = 0) out VEC3_NZ_BND_W_VEC vIncoming_w;"), vert);
    assertTrue(vert.contains("gl_Position = vPosition_c;"));
    assertEquals(1, vert.split("// coercion PointObjectToWorld").length - 1, "world position once");
  }

  @Test
  void bothStagesOfEveryProfileValidate() {
    for (Profile p : Profile.all()) {
      WeaveResult r = weave(Fixtures.standard(), WeaverTest.BUMPY_GLASS, p);
      assertTrue(r.succeeded());
      GlslangValidator g = new GlslangValidator();
      assertTrue(g.validate(r.glsl(), p).accepted(), p.name());
      GlslangValidator.Result v = g.validate(r.vertex().glsl(), p, Stage.VERTEX);
      assertTrue(v.accepted(), p.name() + ": " + v.output());
    }
  }

  @Test
  void aUnitVaryingArrivesWithoutUnitLengthAndIsRenormalized() {
    AtomLibrary lib =
        Fixtures.library(
            """
        !!! START VaryingLightDir
        !!! @stage vertex
        !!! @uniform lightDir_w:VEC3_U_W_VEC
        !!! @return vLight_w:VEC3_U_W_VEC
        vLight_w = lightDir_w;
        !!! END VaryingLightDir
        !!! START Diffuse
        !!! @varying vLight_w:VEC3_U_W_VEC unit in the vertex stage only
        !!! @param l:VEC3_U_W_VEC = vLight_w
        !!! @param n:VEC3_U_W_NOR = nor
        !!! @varying nor:VEC3_O_NOR
        !!! @return c:VEC4_RGB
        c = vec4(max(dot(n, l), 0.0));
        !!! END Diffuse
        """);
    WeaveResult r = weave(lib, "node d = Diffuse\n", Profile.GLSL330);
    assertTrue(r.succeeded(), Fixtures.messages(r.diagnostics()));
    assertTrue(r.glsl().contains("in VEC3_W_VEC vLight_w;"), r.glsl());
    assertTrue(
        r.glsl().contains("// coercion NormalizeDirection: VEC3_W_VEC -> VEC3_U_W_VEC"), r.glsl());
    assertTrue(r.vertex().glsl().contains("out VEC3_U_W_VEC vLight_w;"), r.vertex().glsl());
  }

  @Test
  void aVaryingNoVertexAtomProvidesIsAnError() {
    AtomLibrary lib =
        Fixtures.library(
            """
        !!! START Glow
        !!! @varying vGlow:FLOAT
        !!! @param g:FLOAT = vGlow
        !!! @return c:VEC4_RGB
        c = vec4(g);
        !!! END Glow
        """);
    WeaveResult r = weave(lib, "node g = Glow\n", Profile.GLSL110);
    assertNull(r.glsl());
    assertEquals(DiagnosticCode.WEAVE_NO_PROVIDER, r.errors().get(0).code());
    assertEquals("test1.atom", r.errors().get(0).position().path());
    WeaveResult fragmentOnly = new Weaver(lib).weave(WeaveRequest.of("t.tree", "node g = Glow\n"));
    assertTrue(fragmentOnly.succeeded(), "the fragment stage alone needs no provider");
  }
}
