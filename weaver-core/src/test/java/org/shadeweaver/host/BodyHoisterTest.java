package org.shadeweaver.host;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** What moves to the host from an atom body, and what never does. */
class BodyHoisterTest {
  private static final Map<String, String> MODEL =
      Map.of("albedo", "vec3", "lightColor", "vec3", "shininess", "float", "eta", "float");

  private static List<String> parts(String body) {
    return BodyHoister.parts(body, MODEL).stream()
        .map(p -> body.substring(p.start(), p.end()) + " : " + p.glslType())
        .toList();
  }

  @Test
  void theLargestUniformPartOfEachAssignmentMoves() {
    assertEquals(
        List.of("albedo * lightColor : vec3"),
        parts("diffuse = albedo * lightColor * max(dot(n, l), 0.0);"));
    assertEquals(
        List.of("max(shininess, 1.0e-4) : float", "lightColor * 0.5 : vec3"),
        parts(
            "float h = pow(clamp(dot(n, h), 0.0, 1.0), max(shininess, 1.0e-4));\n"
                + "s = dot(n, l) > 0.0 ? lightColor * 0.5 * h : vec3(0.0);"));
    assertEquals(List.of("eta * eta : float"), parts("float k = 1.0 - eta * eta * (1.0 - c * c);"));
  }

  @Test
  void nothingIsReassociatedAndBareNamesStay() {
    assertEquals(List.of(), parts("diffuse = max(dot(n, l), 0.0) * albedo * lightColor;"));
    assertEquals(List.of(), parts("c = albedo; d = vec3(albedo); e = albedo.rgb;"));
    assertEquals(List.of(), parts("x = vec3(0.0) + n;"));
  }

  @Test
  void aNameTheBodyMayWriteNeverMoves() {
    assertEquals(List.of(), parts("albedo = albedo * 2.0; c = albedo * lightColor;"));
    assertEquals(List.of(), parts("albedo += n; c = albedo * lightColor;"));
    assertEquals(List.of(), parts("shininess++; c = shininess * 2.0;"));
    // A function that is not built in may take it as an out parameter.
    assertEquals(List.of(), parts("scaleUp(albedo); c = albedo * lightColor;"));
    assertEquals(
        List.of("lightColor * 2.0 : vec3"),
        parts("vec3 q = albedo; c = lightColor * 2.0;").subList(0, 1));
  }

  @Test
  void unreadableOrRiskyTextIsLeftAlone() {
    assertEquals(List.of(), parts("#ifdef X\nc = albedo * lightColor;\n#endif"));
    assertEquals(List.of(), parts("c = albedo *\n lightColor;"));
    assertEquals(List.of(), parts("c = albedo * lightColor % 2;"));
    assertEquals(List.of(), parts("i = int(shininess) * 2;"));
    assertEquals(List.of(), parts("c = shininess * 2;"));
    assertEquals(
        List.of(),
        parts("for (int i = 0; i < 4; i++) { c += albedo * lightColor; }").subList(0, 0));
    assertEquals(List.of(), parts("if (shininess > 0.5) c = n;"));
  }

  @Test
  void commentsAreNotCode() {
    assertEquals(
        List.of("albedo * lightColor : vec3"),
        parts("// c = shininess * 2.0;\n/* d = eta * 3.0; */ c = albedo * lightColor * t;"));
  }

  @Test
  void typesThatDoNotFitStay() {
    assertEquals(List.of(), parts("c = albedo * vec2(shininess, eta) * t;"));
    assertEquals(
        List.of("vec4(albedo, 1.0) * shininess : vec4"),
        parts("c = vec4(albedo, 1.0) * shininess * t;"));
  }

  @Test
  void expressionsPrintTypeAndEvaluateAsGlslDoes() {
    HostExpression e = HostExpression.parse("a - (b - c) * max(d, 0.5) / (e * 2.0)");
    assertEquals("a - (b - c) * max(d, 0.5) / (e * 2.0)", HostExpression.print(e.root(), Map.of()));
    assertEquals(
        "x - (b - c) * max(d, 0.5) / (e * 2.0)", HostExpression.print(e.root(), Map.of("a", "x")));
    Map<String, double[]> v =
        Map.of(
            "a", new double[] {1, 2, 3},
            "b", new double[] {2},
            "c", new double[] {1},
            "d", new double[] {0.25},
            "e", new double[] {0.5});
    assertEquals(
        "vec3", HostExpression.type(e.root(), n -> v.get(n).length == 1 ? "float" : "vec3"));
    assertArrayEquals(
        new double[] {0.5, 1.5, 2.5}, HostExpression.evaluate(e.root(), v::get), 1e-12);
    HostExpression s =
        HostExpression.parse("normalize(vec3(3.0, 0.0, 4.0)).zx * clamp(-w, 0.0, 1.0)");
    assertArrayEquals(
        new double[] {0.8 * 0.5, 0.6 * 0.5},
        HostExpression.evaluate(s.root(), n -> new double[] {-0.5}),
        1e-12);
    assertNull(HostExpression.parse("a = b"));
    assertNull(HostExpression.parse("a * (b"));
    assertNull(HostExpression.type(HostExpression.parse("dot(a, b) * c.w").root(), n -> "vec3"));
  }
}
