package org.shadeweaver.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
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
import org.shadeweaver.validate.GlslangValidator;

/**
 * Renders a lit, textured sphere through the real harness on lavapipe, with a hand-written shader
 * pair and hand-made interfaces, and checks the image. Never skipped: a missing harness, glslang or
 * Vulkan driver fails the test (STYLE.md, "Render tests run in CI, always").
 */
class HarnessRenderTest {
  @TempDir Path work;

  static final String VERTEX =
      """
      #version 450
      layout(std140, set = 0, binding = 0) uniform VertexBlock {
        mat4 matO2C;
        mat4 matNorO2W;
      };
      layout(location = 0) in vec3 position;
      layout(location = 1) in vec3 normal;
      layout(location = 3) in vec2 texcoord;
      layout(location = 0) out vec3 nor_w;
      layout(location = 1) out vec2 texCoo;
      void main(void) {
        nor_w = (matNorO2W * vec4(normal, 0.0)).xyz;
        texCoo = texcoord;
        gl_Position = matO2C * vec4(position, 1.0);
      }
      """;

  static final String FRAGMENT =
      """
      #version 450
      layout(std140, set = 0, binding = 1) uniform FragmentBlock {
        vec3 lightPos_w;
        vec3 diffuseColor;
      };
      layout(set = 0, binding = 2) uniform sampler2D diffuseTex;
      layout(location = 0) in vec3 nor_w;
      layout(location = 1) in vec2 texCoo;
      layout(location = 0) out vec4 fragColor;
      void main(void) {
        float lambert = max(dot(normalize(nor_w), normalize(lightPos_w)), 0.0);
        fragColor = vec4(diffuseColor * texture(diffuseTex, texCoo).rgb * lambert, 1.0);
      }
      """;

  static ShaderVariable uniform(String name, String type, String glsl, int binding, int offset) {
    return new ShaderVariable(
        name, ShaderVariable.Role.UNIFORM, type, glsl, List.of(), binding, -1, offset, false);
  }

  @Test
  void litSphereOnBackground() throws Exception {
    Path harness = Harness.executable();
    ShaderInterface vertex =
        new ShaderInterface(
            "vulkan",
            "vertex",
            List.of(
                uniform("matO2C", "MAT4_O2C", "mat4", 0, 0),
                uniform("matNorO2W", "MAT4_O2W_NOR", "mat4", 0, 64)),
            128);
    ShaderInterface fragment =
        new ShaderInterface(
            "vulkan",
            "fragment",
            List.of(
                uniform("lightPos_w", "VEC3_W_PNT", "vec3", 1, 0),
                uniform("diffuseColor", "VEC3_RGB", "vec3", 1, 16),
                new ShaderVariable(
                    "diffuseTex",
                    ShaderVariable.Role.SAMPLER,
                    "TEX2D",
                    "sampler2D",
                    List.of(),
                    2,
                    -1,
                    -1,
                    false)),
            32);
    Diagnostics d = new Diagnostics();
    Scene scene =
        new SceneParser(d)
            .parse(
                new SourceFile(
                    "sphere.scene",
                    """
        mesh sphere radius=1 segments=48 rings=24
        model rotate=0,30,0
        camera eye=0,0,4 target=0,0,0 fov=40
        light position=0,0,10
        uniform diffuseColor = 1,0.8,0.6
        texture diffuseTex = checker size=64 squares=8 a=1,1,1 b=0.5,0.5,0.5
        background 0.1,0.1,0.12
        image width=64 height=48
        """),
                work);
    RenderInputs inputs = RenderInputs.prepare(scene, vertex, fragment, work.resolve("in"), d);
    assertNotNull(inputs, () -> d.list().stream().map(Diagnostic::format).toList().toString());
    assertEquals(List.of(), d.list());

    Path vert = compile(VERTEX, "vert");
    Path frag = compile(FRAGMENT, "frag");
    Path out = work.resolve("out.rgba32f");
    List<String> args = inputs.arguments(vert, frag, out);
    WeaverRender.Result r = new WeaverRender(harness).run(args, 120);
    assertEquals(0, r.exitCode(), () -> args + "\n" + r.output());
    assertTrue(r.output().contains("nonfinite: 0"), r.output());

    RenderedImage image = RenderedImage.read(out);
    assertEquals(64, image.width());
    assertEquals(48, image.height());
    assertEquals(0, image.nonFiniteCount());
    float[] centre = image.pixel(32, 24);
    assertTrue(centre[0] > 0.4 && centre[0] > centre[2], "lit, warm centre: " + centre[0]);
    assertArrayEquals(new float[] {0.1f, 0.1f, 0.12f, 1}, image.pixel(0, 0), 1e-6f);
    assertArrayEquals(new float[] {0.1f, 0.1f, 0.12f, 1}, image.pixel(63, 47), 1e-6f);
    // Upright: the sphere is centred, so rows 2 above and below the centre are both lit.
    assertTrue(image.pixel(32, 10)[0] > 0.1 && image.pixel(32, 38)[0] > 0.1);
    Path png = work.resolve("out.png");
    image.writePng(png, false);
    assertTrue(Files.size(png) > 100);
  }

  private Path compile(String glsl, String stage) throws IOException {
    GlslangValidator.Result r =
        new GlslangValidator().validate(glsl, List.of("-V", "-S", stage), true);
    assertTrue(r.accepted(), r.output());
    Path file = work.resolve(stage + ".spv");
    Files.write(file, r.spirv());
    return file;
  }
}
