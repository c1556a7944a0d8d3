package org.shadeweaver.rendertests;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.render.RenderJob;
import org.shadeweaver.render.RenderedImage;
import org.shadeweaver.render.Scene;
import org.shadeweaver.render.SceneParser;
import org.shadeweaver.render.SceneSpaces;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.space.SpaceModel;

/**
 * The space-free paper's Table 2 refraction and parallax mapping ({@code
 * examples/space-free/refraction}, {@code examples/space-free/parallax-mapping}) against their
 * experts' hand-written pairs:
 *
 * <ol>
 *   <li>refraction: with the scene's {@code unitary O2W,W2E} the weaver refracts in world space,
 *       where the environment map is (the expert's choice: the lookup needs no transform), and
 *       still does with only {@code W2E} (a scaled model); with nothing declared, eye space;
 *   <li>parallax mapping: with the scene's {@code unitary T2O,O2W,W2E}, tangent space for the
 *       lighting and the light and view vectors formed in object space per vertex and taken to
 *       tangent space there, as the expert's; object, world and eye space with less declared;
 *   <li>every one of those weaves renders the expert pair's picture within 1/255 per channel, with
 *       no non-finite pixel, under the Khronos validation layer; and where the refraction expert's
 *       assumption is broken (a non-uniformly scaled model, its normal taken by the model matrix)
 *       its picture is wrong and the woven one is not.
 * </ol>
 *
 * The harness must be built; a missing harness fails.
 */
class SpaceFreeTable2RenderTest {
  /** The examples this test owns; {@link SpaceFreeRenderTest} leaves them out. */
  static final Set<String> EXAMPLES = Set.of("refraction", "parallax-mapping");

  static final Path ROOT = Path.of("examples/space-free");
  static final Path WORK = Path.of("render-tests/target/space-free");

  @TempDir Path scratch;

  private static Path tree(String name) {
    return ROOT.resolve(name).resolve(name + ".tree");
  }

  private static Path scene(String name) {
    return ROOT.resolve(name).resolve("scene.scene");
  }

  private static RenderJob.Reference expert(String name) {
    return new RenderJob.Reference(
        ROOT.resolve(name).resolve("expert.frag"), ROOT.resolve(name).resolve("expert.vert"));
  }

  @Test
  void refractionRefractsWhereTheEnvironmentIs() {
    Diagnostics d = new Diagnostics();
    Scene scene = new SceneParser(d).read(scene("refraction"));
    assertNotNull(scene, () -> SpaceFreeRenderTest.messages(d));
    assertEquals(Set.of("O2W", "W2E"), scene.unitaryCodes());
    WeaveResult declared = weave("refraction", SceneSpaces.declared(scene, null, d));
    assertEquals(Map.of("incoming", "W", "refr", "W"), declared.spaces().spaces());
    // The view's rigidity for the metric work in world space; the model's, as the expert's
    // mat3(matO2W), for taking the normal to world space by the model matrix itself.
    assertEquals(Set.of("O2W", "W2E"), declared.spaces().assumptions());
    // As the expert's: a world-space normal and incoming direction, the lookup untransformed.
    assertEquals(
        Set.of("VEC3_BND_W_NOR", "VEC3_NZ_BND_W_VEC"),
        Set.copyOf(
            declared.shaderInterface().withRole(ShaderVariable.Role.VARYING).stream()
                .map(ShaderVariable::semanticType)
                .toList()),
        declared.shaderInterface().variables().toString());
    assertFalse(declared.glsl().contains("ToWorld"), declared.glsl());
    WeaveResult none = weave("refraction", SceneSpaces.declared(scene, Set.of(), d));
    assertEquals(Map.of("incoming", "E", "refr", "E"), none.spaces().spaces());
    assertTrue(none.glsl().contains("coercion DirectionEyeToWorld"), none.glsl());
    assertEquals(List.of(), d.list().stream().filter(Diagnostic::isError).toList());
  }

  @Test
  void parallaxMappingLightsInTangentSpace() {
    Diagnostics d = new Diagnostics();
    Scene scene = new SceneParser(d).read(scene("parallax-mapping"));
    assertNotNull(scene, () -> SpaceFreeRenderTest.messages(d));
    assertEquals(Set.of("T2O", "O2W", "W2E"), scene.unitaryCodes());
    WeaveResult declared = weave("parallax-mapping", SceneSpaces.declared(scene, null, d));
    assertEquals(
        Map.of("view", "O", "light", "O", "diffuse", "T", "specular", "T"),
        declared.spaces().spaces());
    // The expert's three varyings: the texture coordinate, L and V in tangent space.
    assertEquals(
        List.of("VEC2_TEX", "VEC3_BND_T_VEC", "VEC3_NZ_BND_T_VEC"),
        declared.shaderInterface().withRole(ShaderVariable.Role.VARYING).stream()
            .map(ShaderVariable::semanticType)
            .sorted()
            .toList(),
        declared.shaderInterface().variables().toString());
    assertEquals(
        Map.of("view", "O", "light", "O", "diffuse", "O", "specular", "O"),
        weave("parallax-mapping", new SpaceModel(Set.of("O2W", "W2E"))).spaces().spaces());
    assertEquals(
        "E", weave("parallax-mapping", new SpaceModel(Set.of())).spaces().spaces().get("diffuse"));
    assertEquals(List.of(), d.list().stream().filter(Diagnostic::isError).toList());
  }

  @Test
  void refractionRendersLikeTheExpertPair() throws IOException {
    Path scaled = scaled(scene("refraction"), "1.5", false);
    rendersAlike("refraction", scene("refraction"), Set.of("O2W", "W2E"), "world");
    rendersAlike("refraction", scene("refraction"), Set.of("W2E"), "world-view-only");
    rendersAlike("refraction", scene("refraction"), Set.of(), "eye");
    // A uniformly scaled ball: the expert's normal by the model matrix is still a normal (only
    // its length changes, and it is renormalized), so W2E alone is the whole promise needed.
    rendersAlike("refraction", scaled, Set.of("W2E"), "scaled-world");
  }

  @Test
  void parallaxMappingRendersLikeTheExpertPair() throws IOException {
    Path scene = scene("parallax-mapping");
    rendersAlike("parallax-mapping", scene, Set.of("T2O", "O2W", "W2E"), "tangent");
    rendersAlike("parallax-mapping", scene, Set.of("O2W", "W2E"), "object");
    rendersAlike("parallax-mapping", scene, Set.of("W2E"), "world");
    rendersAlike("parallax-mapping", scene, Set.of(), "eye");
  }

  /**
   * The refraction expert takes the normal to world space by the model matrix, right only for a
   * rigid (or uniformly scaled) model. Scale it non-uniformly and declare only the view rigid: the
   * weaver still refracts in world space, with the normal by the inverse transpose, and the
   * expert's picture is off by far more than rounding.
   */
  @Test
  void theRefractionExpertIsWrongWhereItsAssumptionIs() throws IOException {
    Path scene = scaled(scene("refraction"), "1,1.6,0.7", false);
    Diagnostics d = new Diagnostics();
    RenderJob.Outcome o =
        RenderJob.render(
            SpaceFreeRenderTest.WEAVER,
            tree("refraction"),
            scene,
            expert("refraction"),
            new RenderJob.Options(RenderJob.defaultHarness(), 96, 96, 1, true)
                .withUnitary(Set.of("W2E")),
            WORK.resolve("refraction").resolve("scaled"),
            d);
    assertNotNull(o, () -> SpaceFreeRenderTest.messages(d));
    assertEquals(Map.of("incoming", "W", "refr", "W"), o.weave().spaces().spaces());
    assertTrue(
        o.weave().vertex().glsl().contains("matNorO2W"), "the normal by the inverse transpose");
    double max = SpaceFreeRenderTest.maxDifference(o.woven().image(), o.reference().image());
    assertTrue(max > 0.05, "a non-uniform scale should break the expert's normal: " + max);
  }

  private void rendersAlike(String name, Path scene, Set<String> unitary, String dir)
      throws IOException {
    Diagnostics d = new Diagnostics();
    Path work = WORK.resolve(name).resolve(dir);
    RenderJob.Outcome o =
        RenderJob.render(
            SpaceFreeRenderTest.WEAVER,
            tree(name),
            scene,
            expert(name),
            SpaceFreeRenderTest.OPTIONS.withUnitary(unitary),
            work,
            d);
    String what = name + " with " + (unitary.isEmpty() ? "nothing" : unitary) + " declared";
    assertNotNull(o, () -> what + ": " + SpaceFreeRenderTest.messages(d));
    assertEquals(
        List.of(),
        d.list().stream().filter(x -> x.code() != DiagnosticCode.SCENE_UNUSED).toList(),
        () -> what + ": the scene gives both pairs everything: " + SpaceFreeRenderTest.messages(d));
    WeaveResult direct = weave(name, new SpaceModel(unitary));
    assertEquals(direct.spaces().spaces(), o.weave().spaces().spaces(), what);
    RenderedImage a = o.woven().image();
    RenderedImage b = o.reference().image();
    assertEquals(0, a.nonFiniteCount(), what);
    assertEquals(0, b.nonFiniteCount(), what);
    double max = SpaceFreeRenderTest.maxDifference(a, b);
    assertTrue(
        max <= 1.0 / 255,
        what + ": woven and expert differ by " + max * 255 + "/255; shaders in " + work);
    assertTrue(
        SpaceFreeRenderTest.litPixels(a) > a.width() * a.height() / 10,
        what + ": the object fills the picture");
  }

  /** The scene with the model scaled, its unitary statement kept or dropped. */
  private Path scaled(Path scene, String scale, boolean declare) throws IOException {
    List<String> lines = new ArrayList<>();
    for (String l : Files.readAllLines(scene)) {
      if (l.startsWith("unitary")) {
        if (declare) lines.add(l);
      } else {
        lines.add(l.startsWith("model ") ? l + " scale=" + scale : l);
      }
    }
    assertTrue(lines.stream().anyMatch(l -> l.contains("scale=" + scale)), "a model line");
    return Files.write(scratch.resolve("scaled-" + scale.replace(',', '_') + ".scene"), lines);
  }

  private static WeaveResult weave(String name, SpaceModel spaces) {
    assertNotNull(spaces);
    WeaveResult r =
        SpaceFreeRenderTest.WEAVER.weave(
            RenderJob.request(tree(name), spaces, SpaceFreeRenderTest.OPTIONS));
    assertTrue(r.succeeded(), () -> r.errors().toString());
    assertNotNull(r.spaces());
    return r;
  }
}
