package org.shadeweaver.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.shadeweaver.emit.ShaderInterface;
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;

class RenderInputsTest {
  @TempDir Path work;

  private final Diagnostics d = new Diagnostics();

  private Scene scene(String text) {
    Scene s = new SceneParser(d).parse(new SourceFile("r.scene", text), work);
    assertNotNull(s);
    return s;
  }

  private static ShaderVariable u(String name, String type, String glsl, int offset) {
    return HarnessRenderTest.uniform(name, type, glsl, 1, offset);
  }

  private static ShaderVariable sampler(String name, String type, String glsl, int binding) {
    return new ShaderVariable(
        name, ShaderVariable.Role.SAMPLER, type, glsl, List.of(), binding, -1, -1, false);
  }

  private List<String> lines() {
    return d.list().stream()
        .map(x -> x.code().code() + " " + x.position().line() + " " + x.severity().label())
        .toList();
  }

  @Test
  void bumpyGlassFragmentBindsEverything() throws Exception {
    ShaderInterface fs =
        new ShaderInterface(
            "vulkan",
            "fragment",
            List.of(
                u("bumpBias", "FLOAT", "float", 0),
                u("bumpScale", "FLOAT", "float", 4),
                u("matNorO2W", "MAT4_O2W_NOR", "mat4", 16),
                u("etaRatio", "FLOAT", "float", 80),
                sampler("heightTex", "TEX2D", "sampler2D", 2),
                sampler("normalMap", "TEX2D", "sampler2D", 3),
                sampler("evtCubeMap", "TEXCUBE", "samplerCube", 4)),
            96);
    Scene s =
        scene(
            """
        mesh sphere segments=8 rings=4
        model scale=2
        uniform bumpBias = -0.02
        uniform bumpScale = 0.04
        uniform etaRatio = 0.66
        texture heightTex = bumps size=16 count=4
        texture normalMap = normals-from heightTex
        texture evtCubeMap = sky size=8
        """);
    RenderInputs in = RenderInputs.prepare(s, null, fs, work, d);
    assertNotNull(in);
    assertEquals(List.of(), d.list());
    ByteBuffer block =
        ByteBuffer.wrap(Files.readAllBytes(in.fragmentUniforms())).order(ByteOrder.LITTLE_ENDIAN);
    assertEquals(96, block.capacity());
    assertEquals(-0.02f, block.getFloat(0));
    assertEquals(0.04f, block.getFloat(4));
    assertEquals(0.5f, block.getFloat(16), "normal matrix of scale 2");
    assertEquals(0.66f, block.getFloat(80));
    assertNull(in.vertexUniforms());
    assertEquals(3, in.textures().size());
    assertTrue(in.textures().get(2).cube());
    List<String> args = in.arguments(Path.of("v.spv"), Path.of("f.spv"), Path.of("o"));
    assertTrue(args.containsAll(List.of("--fs-uniforms", "--clear", "0,0,0,1", "--width", "256")));
    assertTrue(args.contains("4:cube:" + work.resolve("tex-4-evtCubeMap.tex")), args.toString());
    assertTrue(Files.size(in.mesh()) > 16);
  }

  @Test
  void derivedUniformsAreComputedFromTheirInputsOnTheHost() throws Exception {
    // An atom body's work on uniforms alone, moved out of the shader: the inputs need not be
    // declared by it (lightColor is the scene's light, bound by its name and type).
    ShaderInterface fs =
        new ShaderInterface(
            "vulkan",
            "fragment",
            List.of(
                u("diffuseColor_lightColor", "VEC3_RGB", "vec3", 0),
                u("shininess_host", "FLOAT", "float", 12),
                u("lightPos_o", "VEC3_O_PNT", "vec3", 16)),
            32,
            java.util.Map.of(
                "diffuseColor_lightColor", "diffuseColor * lightColor",
                "shininess_host", "max(shininess, 1.0e-4)",
                "lightPos_o", "PointWorldToObject(ExtendPoint(lightPos_w))"),
            null,
            java.util.Map.of(
                "diffuseColor", "VEC3_RGB",
                "lightColor", "VEC3_RGB",
                "shininess", "FLOAT",
                "lightPos_w", "VEC3_W_PNT"));
    Scene s =
        scene(
            """
        mesh sphere segments=8 rings=4
        model translate=1,0,0
        light position=2,3,4 color=0.5,0.25,1
        uniform diffuseColor = 0.8,0.4,0.2
        uniform shininess = 0
        """);
    RenderInputs in = RenderInputs.prepare(s, null, fs, work, d);
    assertNotNull(in);
    assertEquals(List.of(), d.list());
    ByteBuffer block =
        ByteBuffer.wrap(Files.readAllBytes(in.fragmentUniforms())).order(ByteOrder.LITTLE_ENDIAN);
    assertEquals(0.4f, block.getFloat(0));
    assertEquals(0.1f, block.getFloat(4));
    assertEquals(0.2f, block.getFloat(8));
    assertEquals(1.0e-4f, block.getFloat(12));
    // A coercion path is bound by its type as before: the light in object space.
    assertEquals(1f, block.getFloat(16));
    assertEquals(3f, block.getFloat(20));
  }

  @Test
  void missingValuesGetDefaultsAndWarnings() throws Exception {
    ShaderInterface fs =
        new ShaderInterface(
            "vulkan",
            "fragment",
            List.of(
                u("shininess", "FLOAT", "float", 0),
                u("specularColor", "VEC3_RGB", "vec3", 16),
                u("lightPos_w", "VEC3_W_PNT", "vec3", 32),
                u("matTangent", "MAT4_T2W", "mat4", 48),
                sampler("normalMap", "TEX2D", "sampler2D", 2)),
            112);
    Scene s =
        scene(
            """
        mesh plane
        uniform unused = 1
        texture lonely = checker size=4
        projector eye=0,3,0 target=0,0,0 up=0,0,-1
        """);
    RenderInputs in = RenderInputs.prepare(s, null, fs, work, d);
    assertNotNull(in);
    assertEquals(
        List.of(
            "S010 0 warning",
            "S010 0 warning",
            "S010 0 warning",
            "S010 0 warning",
            "S010 0 warning",
            "S011 2 warning",
            "S011 3 warning",
            "S011 4 warning"),
        lines(),
        d.list().stream().map(Diagnostic::format).toList().toString());
    ByteBuffer block =
        ByteBuffer.wrap(Files.readAllBytes(in.fragmentUniforms())).order(ByteOrder.LITTLE_ENDIAN);
    assertEquals(0.5f, block.getFloat(0));
    assertEquals(1f, block.getFloat(24));
    assertEquals(3f, block.getFloat(36), "default light position 2,3,2.5");
    assertEquals(1f, block.getFloat(48));
    assertEquals(0f, block.getFloat(52));
    assertTrue(
        d.list().get(0).headline().startsWith("r.scene: warning["), d.list().get(0).headline());
  }

  @Test
  void wrongSizesAndKindsAreErrorsAtTheSceneLine() {
    ShaderInterface fs =
        new ShaderInterface(
            "vulkan",
            "fragment",
            List.of(
                u("diffuseColor", "VEC3_RGB", "vec3", 0),
                u("evtCubeMap2", "FLOAT", "float", 12),
                sampler("evtCubeMap", "TEXCUBE", "samplerCube", 2),
                sampler("heightTex", "TEX2D", "sampler2D", 3)),
            16);
    Scene s =
        scene(
            """
        mesh cube
        uniform diffuseColor = 1,0
        texture evtCubeMap = checker
        uniform heightTex = 1
        texture evtCubeMap2 = sky
        """);
    assertNull(RenderInputs.prepare(s, null, fs, work, d));
    assertEquals(
        List.of("S012 2 error", "S012 5 error", "S012 3 error", "S012 4 error"),
        lines(),
        d.list().stream().map(Diagnostic::format).toList().toString());
  }

  @Test
  void vertexAndFragmentBlocksAreSeparate() throws Exception {
    ShaderInterface vs =
        new ShaderInterface(
            "vulkan",
            "vertex",
            List.of(
                HarnessRenderTest.uniform("matO2W", "MAT4_O2W", "mat4", 0, 0),
                HarnessRenderTest.uniform("matLightO2T", "MAT4", "mat4", 0, 64)),
            128);
    ShaderInterface fs =
        new ShaderInterface(
            "vulkan", "fragment", List.of(u("lightColor", "VEC3_RGB", "vec3", 0)), 16);
    Scene s =
        scene(
            """
        mesh cube
        model translate=1,2,3
        light position=0,1,0 color=0.5,0.25,1
        projector eye=2,4,2
        """);
    RenderInputs in = RenderInputs.prepare(s, vs, fs, work, d);
    assertNotNull(in);
    assertEquals(List.of(), d.list());
    ByteBuffer v =
        ByteBuffer.wrap(Files.readAllBytes(in.vertexUniforms())).order(ByteOrder.LITTLE_ENDIAN);
    assertEquals(128, v.capacity());
    assertEquals(2f, v.getFloat(52));
    ByteBuffer f =
        ByteBuffer.wrap(Files.readAllBytes(in.fragmentUniforms())).order(ByteOrder.LITTLE_ENDIAN);
    assertEquals(0.25f, f.getFloat(4));
    List<String> args = in.arguments(Path.of("v"), Path.of("f"), Path.of("o"));
    assertEquals(in.vertexUniforms().toString(), args.get(args.indexOf("--vs-uniforms") + 1));
  }
}
