package org.shadeweaver.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.emit.ShaderInterface;
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;

/**
 * A hand-written pair's interface: glslang's reflection for offsets and bindings, the SPIR-V for
 * locations, the atom library for semantic types, and the harness's layout checked at the
 * declarations. Needs glslangValidator, no harness.
 */
class HandWrittenStageTest {
  static final AtomLibrary LIBRARY = AtomLibrary.standard().library();
  static final Path LAMBERT = Path.of("examples/space-free/lambert");

  @TempDir Path dir;

  private final Diagnostics diagnostics = new Diagnostics();

  private HandWrittenStage compile(Path file, Stage stage) {
    return HandWrittenStage.compile(file, stage, LIBRARY, diagnostics);
  }

  private Path write(String name, String text) throws IOException {
    return Files.writeString(dir.resolve(name), text);
  }

  @Test
  void theExpertLambertPairIsTypedByTheLibrary() {
    HandWrittenStage v = compile(LAMBERT.resolve("expert.vert"), Stage.VERTEX);
    HandWrittenStage f = compile(LAMBERT.resolve("expert.frag"), Stage.FRAGMENT);
    assertNotNull(v, () -> diagnostics.list().toString());
    assertNotNull(f, () -> diagnostics.list().toString());
    assertTrue(HandWrittenStage.checkLinked(v, f, diagnostics));
    ShaderInterface vi = v.shaderInterface();
    // glslang's block size: the end of the last member (std140 rounds only arrays and structs).
    assertEquals(268, vi.uniformBlockSize());
    assertEquals(
        List.of(
            "matO2W MAT4_O2W mat4 0",
            "matW2E MAT4_W2E mat4 64",
            "matE2C MAT4_E2C mat4 128",
            "matW2O MAT4_W2O mat4 192",
            "lightPos_w VEC3_W_PNT vec3 256"),
        vi.withRole(ShaderVariable.Role.UNIFORM).stream()
            .map(HandWrittenStageTest::uniform)
            .toList());
    assertEquals(
        List.of("aPosition 0", "aNormal 1"),
        vi.withRole(ShaderVariable.Role.ATTRIBUTE).stream()
            .map(x -> x.name() + " " + x.location())
            .toList());
    assertEquals(
        List.of("N 0", "L 1"),
        vi.withRole(ShaderVariable.Role.VARYING).stream()
            .map(x -> x.name() + " " + x.location())
            .toList());
    ShaderInterface fi = f.shaderInterface();
    assertEquals(28, fi.uniformBlockSize());
    assertEquals(
        List.of("diffuseColor VEC3_RGB vec3 0", "lightColor VEC3_RGB vec3 16"),
        fi.withRole(ShaderVariable.Role.UNIFORM).stream()
            .map(HandWrittenStageTest::uniform)
            .toList());
    assertEquals("fragColor", fi.withRole(ShaderVariable.Role.OUTPUT).get(0).name());
    assertEquals(List.of(), diagnostics.list());
  }

  private static String uniform(ShaderVariable v) {
    return v.name() + " " + v.semanticType() + " " + v.glslType() + " " + v.offset();
  }

  @Test
  void samplersNamedBlocksAndUnknownNames() throws IOException {
    Path frag =
        write(
            "t.frag",
            """
        #version 450
        layout(std140, set = 0, binding = 1) uniform Material {
            float roughness;
            vec3 diffuseColor;
        } material;
        layout(set = 0, binding = 3) uniform samplerCube evtCubeMap;
        layout(set = 0, binding = 2) uniform sampler2D myPicture;
        layout(location = 0) in vec3 dir;
        layout(location = 0) out vec4 fragColor;
        void main() {
            fragColor = vec4(material.diffuseColor * material.roughness, 1.0)
                * texture(evtCubeMap, dir) * texture(myPicture, dir.xy);
        }
        """);
    HandWrittenStage f = compile(frag, Stage.FRAGMENT);
    assertNotNull(f, () -> diagnostics.list().toString());
    ShaderInterface fi = f.shaderInterface();
    assertEquals(
        List.of("roughness FLOAT float 0", "diffuseColor VEC3_RGB vec3 16"),
        fi.withRole(ShaderVariable.Role.UNIFORM).stream()
            .map(HandWrittenStageTest::uniform)
            .toList());
    assertEquals(
        List.of("myPicture TEX2D sampler2D 2", "evtCubeMap TEXCUBE samplerCube 3"),
        fi.withRole(ShaderVariable.Role.SAMPLER).stream()
            .map(x -> x.name() + " " + x.semanticType() + " " + x.glslType() + " " + x.binding())
            .toList());
  }

  @Test
  void theHarnessLayoutIsCheckedAtTheDeclarations() throws IOException {
    Path vert =
        write(
            "bad.vert",
            """
        #version 450
        layout(std140, set = 0, binding = 1) uniform VertexUniforms {
            mat4 matO2W;
            vec3 matE2C;
        };
        layout(location = 0) in vec3 aPosition;
        layout(location = 5) in vec2 extra;
        void main() {
            gl_Position = matO2W * vec4(aPosition + matE2C + vec3(extra, 0.0), 1.0);
        }
        """);
    assertNull(compile(vert, Stage.VERTEX));
    assertEquals(
        List.of("2 S012", "4 S012", "7 S012"),
        diagnostics.list().stream().map(x -> x.position().line() + " " + x.code().code()).toList(),
        () -> diagnostics.list().stream().map(Diagnostic::format).toList().toString());
    assertTrue(diagnostics.list().get(0).message().contains("binding 0"));
    assertTrue(diagnostics.list().get(1).message().contains("MAT4_E2C"));
    assertTrue(diagnostics.list().get(2).message().contains("location 5"));
  }

  @Test
  void unmatchedVaryingsAreReportedAtTheFragmentInput() throws IOException {
    Path vert =
        write(
            "v.vert",
            """
        #version 450
        layout(location = 0) in vec3 aPosition;
        layout(location = 0) out vec3 a;
        layout(location = 1) out vec2 b;
        void main() {
            a = aPosition;
            b = aPosition.xy;
            gl_Position = vec4(aPosition, 1.0);
        }
        """);
    Path frag =
        write(
            "f.frag",
            """
        #version 450
        layout(location = 0) in vec3 a;
        layout(location = 1) in vec3 b;
        layout(location = 2) in float c;
        layout(location = 0) out vec4 fragColor;
        void main() {
            fragColor = vec4(a + b, c);
        }
        """);
    HandWrittenStage v = compile(vert, Stage.VERTEX);
    HandWrittenStage f = compile(frag, Stage.FRAGMENT);
    assertNotNull(v);
    assertNotNull(f);
    assertFalse(HandWrittenStage.checkLinked(v, f, diagnostics));
    assertEquals(
        List.of("3 S012", "4 S012"),
        diagnostics.list().stream().map(x -> x.position().line() + " " + x.code().code()).toList());
    assertTrue(
        diagnostics.list().get(0).message().contains("writes a vec2 'b'"),
        diagnostics.list().get(0).message());
    assertTrue(diagnostics.list().get(1).message().contains("writes nothing at location 2"));
  }

  @Test
  void glslangErrorsAreReportedAtTheirLines() throws IOException {
    Path frag =
        write(
            "e.frag",
            "#version 450\nlayout(location = 0) out vec4 fragColor;\n"
                + "void main() {\n    fragColor = vec3(1.0);\n}\n");
    assertNull(compile(frag, Stage.FRAGMENT));
    assertEquals(DiagnosticCode.VALIDATION_REJECTED, diagnostics.list().get(0).code());
    assertEquals(4, diagnostics.list().get(0).position().line());
  }
}
