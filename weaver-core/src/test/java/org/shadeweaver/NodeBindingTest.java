package org.shadeweaver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.program.LinkSource;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeNode;
import org.shadeweaver.tree.TreeParser;
import org.shadeweaver.validate.GlslangValidator;

/**
 * Per-node bindings ({@code node fill = LightVector(lightPos_w = fillPos)}): a node's globals read
 * under other names or as constants, so a second light needs no copied atoms.
 */
class NodeBindingTest {
  private static final Weaver WEAVER = new Weaver(Fixtures.standard());

  static final String TWO_LIGHTS =
      """
      shader "Two lights"
      node key      = LightVector
      node keyDiff  = Lambert
      node keyLit   = Illuminate
      node fill     = LightVector(lightPos_w = fillPos)
      node fillDiff = Lambert(diffuseColor = diffuseColor)
      node fillLit  = Illuminate(lightColor = fillColor)
      node sum      = AddRgb
      key -> keyDiff -> keyLit -> sum
      fill -> fillDiff -> fillLit -> sum
      """;

  @Test
  void aBoundNameThatIsNoGlslIdentifierIsRefused() {
    // Found by HostileProperties: tree names may be any letters, a bound global is GLSL.
    WeaveResult r =
        WEAVER.weave(
            WeaveRequest.of(
                "t.tree",
                "node l = LightVector\nnode d = Lambert(diffuseColor = dif\u00e9)\nl -> d\n"));
    assertFalse(r.succeeded());
    assertTrue(
        r.diagnostics().stream()
            .anyMatch(x -> x.code().code().equals("T021") && x.position().line() == 2),
        r.diagnostics().toString());
  }

  @Test
  void theParserReadsNamesAndConstants() {
    Diagnostics d = new Diagnostics();
    ShadeTree tree =
        new TreeParser(d)
            .parse(
                new SourceFile(
                    "t.tree",
                    "node a = Illuminate(lightColor = (1, -0.5, 2.5e-3))\n"
                        + "node b = BlinnSpecular(shininess = 64, specularColor = spec2)\n"
                        + "a -> b\n"));
    assertFalse(d.hasErrors(), d.list().toString());
    TreeNode a = tree.node("a");
    assertEquals(List.of(1.0, -0.5, 2.5e-3), a.binding("lightColor").constant());
    assertEquals("lightColor = (1.0, -0.5, 0.0025)", a.binding("lightColor").toString());
    TreeNode b = tree.node("b");
    assertEquals(List.of(64.0), b.binding("shininess").constant());
    assertEquals("spec2", b.binding("specularColor").name());
    assertEquals(2, b.binding("shininess").position().line());
  }

  @Test
  void twoLightsWeaveWithTheirOwnUniformsAndValidateInEveryProfile() {
    GlslangValidator glslang = new GlslangValidator();
    for (Profile p : Profile.all()) {
      WeaveResult r =
          WEAVER.weave(
              WeaveRequest.of("two.tree", TWO_LIGHTS).withProfile(p).withVertexStage(true));
      assertTrue(r.succeeded(), () -> Fixtures.messages(r.diagnostics()));
      assertEquals(List.of(), r.diagnostics(), () -> Fixtures.messages(r.diagnostics()));
      List<String> uniforms =
          r.shaderInterface().withRole(ShaderVariable.Role.UNIFORM).stream()
              .map(ShaderVariable::name)
              .toList();
      assertTrue(
          uniforms.containsAll(List.of("lightPos_w", "fillPos", "lightColor", "fillColor")),
          uniforms.toString());
      assertEquals(1, uniforms.stream().filter("diffuseColor"::equals).count());
      assertEquals("fillPos", r.program().node("fill").input("lightPos").value());
      assertEquals("lightPos_w", r.program().node("key").input("lightPos").value());
      assertTrue(r.glsl().contains("fillColor * reflected"), r.glsl());
      assertTrue(r.glsl().contains("lightColor * reflected"), r.glsl());
      assertTrue(glslang.validate(r.glsl(), p).accepted(), p.name());
      assertTrue(glslang.validate(r.vertex().glsl(), p, Stage.VERTEX).accepted(), p.name());
    }
  }

  @Test
  void aConstantIsWrittenIntoTheNodeAndDeclaresNoUniform() {
    String tree =
        """
        node light = LightVector(lightPos_w = (2, 3, 2.5))
        node diffuse = Lambert
        node lit = Illuminate(lightColor = (1, 0.5, 0.25))
        light -> diffuse -> lit
        """;
    WeaveResult r = WEAVER.weave(WeaveRequest.of("c.tree", tree).withProfile(Profile.VULKAN));
    assertTrue(r.succeeded(), () -> Fixtures.messages(r.diagnostics()));
    assertTrue(r.glsl().contains("vec3(1.0, 0.5, 0.25) * reflected"), r.glsl());
    assertEquals(LinkSource.CONSTANT, r.program().node("light").input("lightPos").source());
    assertEquals("vec3(2.0, 3.0, 2.5)", r.program().node("light").input("lightPos").value());
    assertNotNull(r.shaderInterface());
    for (ShaderVariable v : r.shaderInterface().withRole(ShaderVariable.Role.UNIFORM)) {
      assertFalse(v.name().equals("lightColor") || v.name().equals("lightPos_w"), v.name());
    }
    assertTrue(new GlslangValidator().validate(r.glsl(), Profile.VULKAN).accepted());
  }

  @Test
  void aBindingToAnotherGlobalMustKeepItsKindAndType() {
    WeaveResult r =
        WEAVER.weave(
            WeaveRequest.of(
                "b.tree",
                "node light = LightVector(lightPos_w = diffuseColor)\n"
                    + "node diffuse = Lambert(shininess = 3)\nlight -> diffuse\n"));
    assertFalse(r.succeeded());
    List<String> messages =
        r.diagnostics().stream()
            .filter(d -> d.code() == DiagnosticCode.TREE_BAD_BINDING)
            .map(d -> d.message())
            .toList();
    assertEquals(2, messages.size(), messages.toString());
    assertTrue(messages.get(0).contains("a global means one thing everywhere"), messages.get(0));
    assertTrue(messages.get(1).contains("reads no global 'shininess'"), messages.get(1));
    assertTrue(messages.get(1).contains("diffuseColor"), "lists the globals it reads");
  }

  @Test
  void mergedNodesMustBindAlike() {
    WeaveResult r =
        WEAVER.weave(
            WeaveRequest.of(
                "m.tree",
                "node a = LightVector(lightPos_w = p1)\nnode b = LightVector\n"
                    + "node d = Lambert\na -> d\nb -> d\nmerge a b\n"));
    assertTrue(
        r.diagnostics().stream().anyMatch(d -> d.code() == DiagnosticCode.TREE_MERGE_MISMATCH),
        () -> Fixtures.messages(r.diagnostics()));
  }
}
