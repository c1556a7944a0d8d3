package org.shadeweaver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.space.SpaceModel;
import org.shadeweaver.validate.GlslangValidator;

/**
 * Work of atom bodies on uniforms alone runs on the host (space-free paper, sections 2.3 and 3.1):
 * each part becomes a derived uniform with its expression and inputs in the interface, a uniform
 * the shader no longer reads is no longer declared, one expression in two nodes is one uniform, and
 * the shader still compiles in every profile. The gallery's trees, which have no space-free node,
 * weave as before (their goldens hold).
 */
class HostWorkTest {
  private static final String TWO_LIGHTS =
      """
      node light = FreeLightVector
      node view = FreeViewVector
      node d = FreeLambert
      node s = FreeBlinnSpecular
      node sum = AddRgb
      light -> d -> sum
      light -> s.toLight
      view -> s.toEye
      s -> sum
      """;

  private static WeaveResult weave(Profile profile) {
    WeaveResult r =
        new Weaver(Fixtures.standard())
            .weave(
                WeaveRequest.of("host.tree", TWO_LIGHTS)
                    .withProfile(profile)
                    .withSpaces(new SpaceModel(Set.of("O2W", "W2E"))));
    assertTrue(r.succeeded(), () -> Fixtures.messages(r.diagnostics()));
    return r;
  }

  @Test
  void uniformProductsAndGuardsMoveToTheHost() {
    WeaveResult r = weave(Profile.VULKAN);
    assertEquals(
        Map.of(
            "diffuseColor_lightColor", "diffuseColor * lightColor",
            "specularColor_lightColor", "specularColor * lightColor",
            "shininess_host", "max(shininess, 1.0e-4)"),
        r.shaderInterface().derived());
    assertEquals(
        Map.of(
            "diffuseColor", "VEC3_RGB",
            "lightColor", "VEC3_RGB",
            "specularColor", "VEC3_RGB",
            "shininess", "FLOAT"),
        r.shaderInterface().hostInputs());
    assertTrue(r.glsl().contains("diffuse = diffuseColor_lightColor * max("), r.glsl());
    assertTrue(r.glsl().contains("? specularColor_lightColor * highlight"), r.glsl());
    assertTrue(r.glsl().contains("// diffuseColor * lightColor, computed on the host"), r.glsl());
    // Read by no node any more: not declared, not in the interface.
    for (String gone : new String[] {"lightColor", "diffuseColor", "specularColor", "shininess"}) {
      assertEquals(null, r.shaderInterface().variable(gone), gone);
      assertFalse(r.glsl().matches("(?s).*\\b" + gone + ";.*"), gone);
    }
  }

  @Test
  void everyProfileCompiles() {
    GlslangValidator glslang = new GlslangValidator();
    for (Profile p : Profile.all()) {
      WeaveResult r = weave(p);
      assertTrue(r.shaderInterface().derived().containsKey("shininess_host"), p.name());
      GlslangValidator.Result v = glslang.validate(r.glsl(), p);
      assertTrue(v.accepted(), () -> p.name() + ": " + v.output() + "\n" + r.glsl());
    }
  }

  @Test
  void aTreeWithoutSpaceFreeNodesKeepsItsUniforms() {
    WeaveResult r =
        new Weaver(Fixtures.standard())
            .weave(WeaveRequest.of("g.tree", "node l = LightVector\nnode d = Lambert\nl -> d\n"));
    assertTrue(r.succeeded(), () -> Fixtures.messages(r.diagnostics()));
    assertTrue(r.shaderInterface().derived().isEmpty());
  }
}
