package org.shadeweaver.examples;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.validate.GlslangValidator;
import org.shadeweaver.validate.Reflection;

/**
 * Only what the shader needs: every woven stage of every example declares no uniform, sampler,
 * varying or attribute that it never reads. Vulkan and GLSL 3.30 are compiled to SPIR-V (3.30 as
 * OpenGL SPIR-V, locations and bindings mapped automatically) and checked instruction by
 * instruction; GLSL 1.10 cannot become SPIR-V, so glslang's reflection of its live uniforms and
 * samplers must list every one it declares (its varyings are the same program's as 3.30's).
 */
class UnusedInterfaceTest {
  private static final Weaver WEAVER = new Weaver(AtomLibrary.standard().library());
  private static final GlslangValidator GLSLANG = new GlslangValidator();

  @TestFactory
  Stream<DynamicTest> wovenShadersReadEverythingTheyDeclare() throws IOException {
    List<DynamicTest> tests = new ArrayList<>();
    for (Path tree : Goldens.trees()) {
      for (Profile profile : Profile.all()) {
        tests.add(
            DynamicTest.dynamicTest(
                Goldens.shown(tree) + " " + profile.name(),
                () -> {
                  WeaveResult r =
                      WEAVER.weave(
                          WeaveRequest.of(tree).withProfile(profile).withVertexStage(true));
                  assertTrue(r.succeeded());
                  check(
                      r.glsl(),
                      "frag",
                      profile,
                      r.shaderInterface().variables().stream()
                          .filter(
                              v ->
                                  v.role() == org.shadeweaver.emit.ShaderVariable.Role.UNIFORM
                                      || v.role()
                                          == org.shadeweaver.emit.ShaderVariable.Role.SAMPLER)
                          .map(v -> v.name())
                          .toList());
                  check(
                      r.vertex().glsl(),
                      "vert",
                      profile,
                      r.vertex().shaderInterface().variables().stream()
                          .filter(v -> v.role() == org.shadeweaver.emit.ShaderVariable.Role.UNIFORM)
                          .map(v -> v.name())
                          .toList());
                }));
      }
    }
    return tests.stream();
  }

  private static void check(String glsl, String stage, Profile profile, List<String> uniforms)
      throws IOException {
    if (profile == Profile.GLSL110) {
      GlslangValidator.Result r = GLSLANG.validate(glsl, List.of("-l", "-q", "-S", stage), false);
      assertTrue(r.accepted(), r.output());
      Reflection live = Reflection.parse(r.output());
      for (String u : uniforms)
        assertTrue(live.uniforms().containsKey(u), "declared, never read: " + u);
      return;
    }
    List<String> args =
        profile == Profile.VULKAN
            ? List.of("-V", "-S", stage)
            : List.of("-G", "--auto-map-locations", "--auto-map-bindings", "-S", stage);
    GlslangValidator.Result r = GLSLANG.validate(glsl, args, true);
    assertTrue(r.accepted(), r.output());
    assertNotNull(r.spirv());
    assertEquals(List.of(), SpirvLiveness.unread(r.spirv()), "declared but never read");
  }

  @Test
  void theCheckFindsAnUnreadUniformAndVarying() throws IOException {
    String glsl =
        """
        #version 450
        layout(location = 0) in vec3 used;
        layout(location = 1) in vec3 unusedVarying;
        layout(std140, set = 0, binding = 1) uniform U { float read; float unusedMember; };
        layout(set = 0, binding = 2) uniform sampler2D unusedSampler;
        layout(location = 0) out vec4 c;
        void main(void) { c = vec4(used, read); }
        """;
    GlslangValidator.Result r = GLSLANG.validate(glsl, List.of("-V", "-S", "frag"), true);
    assertTrue(r.accepted(), r.output());
    assertEquals(
        List.of("unusedMember", "unusedSampler", "unusedVarying"),
        SpirvLiveness.unread(r.spirv()).stream().sorted().toList());
  }
}
