package org.shadeweaver.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;

class MatricesTest {
  private static void assertMatrix(Mat4 expected, Mat4 actual, double tolerance) {
    assertArrayEquals(
        expected.columnMajor(),
        actual.columnMajor(),
        tolerance,
        () -> "expected " + expected + " got " + actual);
  }

  @Test
  void inverseAndInverseTranspose() {
    Mat4 m =
        Mat4.translation(1, -2, 3)
            .times(Mat4.rotationY(30))
            .times(Mat4.rotationX(-70))
            .times(Mat4.scaling(2, 0.5, 3));
    assertMatrix(Mat4.identity(), m.times(m.inverse()), 1e-12);
    assertMatrix(m.inverse().transpose(), m.inverseTranspose(), 0);
    // A normal stays perpendicular to a surface tangent under the normal matrix.
    double[] tangent = {1, 2, -1};
    double[] normal = {1, 0, 1};
    double[] t = m.transform(tangent[0], tangent[1], tangent[2], 0);
    double[] n = m.inverseTranspose().transform(normal[0], normal[1], normal[2], 0);
    assertEquals(0, t[0] * n[0] + t[1] * n[1] + t[2] * n[2], 1e-12);
  }

  @Test
  void rotationsAreCounterClockwiseAboutTheirAxes() {
    assertArrayEquals(new double[] {0, 1, 0, 1}, Mat4.rotationZ(90).transform(1, 0, 0, 1), 1e-12);
    assertArrayEquals(new double[] {0, 0, -1, 1}, Mat4.rotationY(90).transform(1, 0, 0, 1), 1e-12);
    assertArrayEquals(new double[] {0, 0, 1, 1}, Mat4.rotationX(90).transform(0, 1, 0, 1), 1e-12);
  }

  @Test
  void projectionDepthRangeIsZeroToOne() {
    Mat4 p = Mat4.perspective(60, 1.5, 0.5, 20, true);
    assertEquals(0, p.transformPoint(new double[] {0, 0, -0.5})[2], 1e-12);
    assertEquals(1, p.transformPoint(new double[] {0, 0, -20})[2], 1e-12);
    double mid = p.transformPoint(new double[] {0, 0, -5})[2];
    assertEquals(true, mid > 0 && mid < 1);
    // Eye-space up maps to clip -Y (the top of a Vulkan framebuffer) with the flip...
    double top = Math.tan(Math.toRadians(30)) * 2;
    assertEquals(-1, p.transformPoint(new double[] {0, top, -2})[1], 1e-12);
    assertEquals(1, p.transformPoint(new double[] {top * 1.5, 0, -2})[0], 1e-12);
    // ... and to +Y without it.
    assertEquals(
        1,
        Mat4.perspective(60, 1.5, 0.5, 20, false).transformPoint(new double[] {0, top, -2})[1],
        1e-12);
  }

  @Test
  void lookAtPutsTheTargetOnTheMinusZAxis() {
    Mat4 v = Mat4.lookAt(new double[] {3, 2, 1}, new double[] {0, 0, 0}, new double[] {0, 1, 0});
    double[] target = v.transformPoint(new double[] {0, 0, 0});
    assertArrayEquals(new double[] {0, 0, -Math.sqrt(14)}, target, 1e-12);
    assertArrayEquals(new double[] {0, 0, 0}, v.transformPoint(new double[] {3, 2, 1}), 1e-12);
  }

  private static SceneBinder binder(String sceneText) {
    Diagnostics d = new Diagnostics();
    Scene s = new SceneParser(d).parse(new SourceFile("m.scene", sceneText), Path.of("."));
    assertEquals(List.of(), d.list());
    return new SceneBinder(s, d);
  }

  private static double[] value(SceneBinder b, String name, String type, String glsl) {
    return b.value(
        new ShaderVariable(
            name, ShaderVariable.Role.UNIFORM, type, glsl, List.of(), 1, -1, 0, false),
        Std140.shape(glsl));
  }

  @Test
  void aKnownPointProjectsWhereExpected() {
    SceneBinder b =
        binder(
            """
        mesh sphere
        model translate=1,0,0
        camera eye=0,0,5 target=0,0,0 fov=90 near=1 far=11
        image width=200 height=100
        """);
    Mat4 o2c = Mat4.ofColumnMajor(value(b, "matO2C", "MAT4_O2C", "mat4"));
    // Object origin -> world (1,0,0) -> eye (1,0,-5): x_ndc = 1/(5*aspect 2) = 0.1.
    double[] ndc = o2c.transformPoint(new double[] {0, 0, 0});
    assertEquals(0.1, ndc[0], 1e-12);
    assertEquals(0, ndc[1], 1e-12);
    assertEquals((11.0 / (1 - 11) * -5 + 11.0 / (1 - 11)) / 5, ndc[2], 1e-12);
    // A point above the centre lands in the upper half of the image (clip y < 0).
    assertEquals(true, o2c.transformPoint(new double[] {-1, 1, 0})[1] < 0);
  }

  @Test
  void transformsComposeAndNormalMatricesAreInverseTransposes() {
    SceneBinder b =
        binder(
            """
        mesh sphere
        model translate=0,1,0 rotate=10,20,30 scale=1,2,3
        camera eye=1,2,4 target=0,0.5,0 fov=50
        """);
    Mat4 o2w = Mat4.ofColumnMajor(value(b, "matO2W", "MAT4_O2W", "mat4"));
    Mat4 w2e = Mat4.ofColumnMajor(value(b, "matW2E", "MAT4_W2E", "mat4"));
    Mat4 o2e = Mat4.ofColumnMajor(value(b, "matO2E", "MAT4_O2E", "mat4"));
    Mat4 e2o = Mat4.ofColumnMajor(value(b, "matE2O", "MAT4_E2O", "mat4"));
    assertMatrix(w2e.times(o2w), o2e, 1e-12);
    assertMatrix(Mat4.identity(), o2e.times(e2o), 1e-12);
    Mat4 nor = Mat4.ofColumnMajor(value(b, "matNorO2W", "MAT4_O2W_NOR", "mat4"));
    assertMatrix(o2w.inverseTranspose(), nor, 1e-12);
    double[] nor3 = value(b, "matNorO2W3", "MAT3_O2W_NOR", "mat3");
    double[] expected3 = o2w.linearPart().inverseTranspose().upper3x3();
    assertArrayEquals(expected3, nor3, 1e-12);
    assertArrayEquals(o2w.upper3x3(), value(b, "m3", "MAT3_O2W", "mat3"), 0);
    double[] eye = value(b, "eyePos_w", "VEC3_W_PNT", "vec3");
    assertArrayEquals(new double[] {1, 2, 4}, eye, 0);
    double[] eyeO = value(b, "eyePos_o", "VEC3_O_PNT", "vec3");
    assertArrayEquals(new double[] {1, 2, 4}, o2w.transformPoint(eyeO), 1e-12);
  }

  @Test
  void projectorMatricesMapToTextureSpace() {
    SceneBinder b =
        binder(
            """
        mesh plane
        model translate=0,0,-1
        projector eye=0,0,4 target=0,0,0 fov=90 near=1 far=9
        """);
    Mat4 w2t = Mat4.ofColumnMajor(value(b, "matLightW2T", "MAT4", "mat4"));
    Mat4 o2t = Mat4.ofColumnMajor(value(b, "matLightO2T", "MAT4", "mat4"));
    double[] centre = w2t.transformPoint(new double[] {0, 0, 0});
    assertArrayEquals(new double[] {0.5, 0.5}, new double[] {centre[0], centre[1]}, 1e-12);
    // Up in the projector's view is up in its texture (v = 1 at the top edge, 4 units away).
    double[] top = w2t.transformPoint(new double[] {0, 4, 0});
    assertEquals(1, top[1], 1e-12);
    double[] right = w2t.transformPoint(new double[] {4, 0, 0});
    assertEquals(1, right[0], 1e-12);
    double[] near = w2t.transformPoint(new double[] {0, 0, 3});
    assertEquals(0, near[2], 1e-12);
    assertArrayEquals(centre, o2t.transformPoint(new double[] {0, 0, 1}), 1e-12);
    Mat4 w2c = Mat4.ofColumnMajor(value(b, "matLightW2C", "MAT4", "mat4"));
    assertEquals(1, w2c.transformPoint(new double[] {0, 0, -5})[2], 1e-12);
  }

  @Test
  void theSemanticTypePicksTheSceneValueAndTheNameOnlyTellsLightFromEye() {
    SceneBinder b =
        binder(
            """
        mesh sphere
        model translate=1,0,0
        camera eye=0,0,5
        light position=2,3,4 color=0.5,0.25,1
        projector eye=0,0,4 target=0,0,0 fov=90 near=1 far=9
        """);
    assertArrayEquals(new double[] {1, 3, 4}, value(b, "lightPos_o", "VEC3_O_PNT", "vec3"), 1e-12);
    assertArrayEquals(new double[] {0, 0, 5, 1}, value(b, "eyePos_w", "VEC4_W_PNT", "vec4"), 0);
    assertArrayEquals(new double[] {0.5, 0.25, 1}, value(b, "lightColor", "VEC3_RGB", "vec3"), 0);
    assertArrayEquals(
        value(b, "matLightW2T", "MAT4", "mat4"), value(b, "matLightTex", "MAT4", "mat4"), 0);
    // A name alone binds nothing: not a point, a colour or a matrix gets the documented default.
    assertArrayEquals(new double[] {0, 0, 0}, value(b, "lightPos_w", "VEC3_W_VEC", "vec3"), 0);
    assertArrayEquals(new double[] {0.5}, value(b, "lightColor", "FLOAT", "float"), 0);
    assertArrayEquals(new double[] {0.5}, value(b, "matLightTex", "FLOAT", "float"), 0);
  }
}
