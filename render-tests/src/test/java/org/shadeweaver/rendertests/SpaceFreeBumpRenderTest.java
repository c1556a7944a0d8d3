package org.shadeweaver.rendertests;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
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
import org.shadeweaver.emit.ShaderInterface;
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
 * Space-free bump mapping (the space-free paper's Listing 3 and Table 2) against an expert's
 * hand-written pair, {@code examples/space-free/bump-mapping/expert.vert} + {@code expert.frag}:
 * tangent space, the light and view vectors formed in object space per vertex and projected on the
 * mesh's tangent frame there, the normal map's normal used as stored. And the paper's deliberately
 * badly placed "view space bump mapping", {@code examples/space-free/view-space-bump/naive.vert} +
 * {@code naive.frag}, against the expert:
 *
 * <ol>
 *   <li>with the scene's {@code unitary T2O,O2W,W2E}, the spaces are the expert's: the lighting
 *       nodes in tangent space, the light and view vectors in object space (taken to tangent space
 *       per vertex, so the fragment stage reads no tangent frame); with nothing declared, eye
 *       space;
 *   <li>they follow the declaration: with only {@code O2W,W2E} the lighting is in object space (the
 *       frame interpolated and the normal taken to object space per pixel); a scaled model cannot
 *       declare {@code O2W}; {@code T2O} alone joins tangent space to object space but neither to
 *       the viewer, so it gives eye space;
 *   <li>the woven render matches the expert pair's within 1/255 per channel with no non-finite
 *       pixel, under the Khronos validation layer, in the spaces chosen with all three codes, with
 *       {@code O2W,W2E} only, and with nothing; where the expert's assumption is broken (a
 *       non-uniformly scaled model) the expert's picture is wrong and the woven one is not;
 *   <li>the naive eye-space pair, with the same scene, renders the expert's picture within 1/255.
 * </ol>
 *
 * The per-pixel frame (object or eye space: the frame interpolated, then applied to the map's
 * normal) and the per-vertex projection (tangent space: the light and view vectors projected at the
 * vertices, then interpolated) are two discretizations of one shading; they differ by the square of
 * the triangles' angular size. The scene's torus is fine enough (192 by 96) that they agree to
 * about 1e-3 (at 96 by 48 they differ by 4.2e-3, just over 1/255). The harness must be built; a
 * missing harness fails.
 */
class SpaceFreeBumpRenderTest {
  static final Path EXAMPLE = Path.of("examples/space-free/bump-mapping");
  static final Path TREE = EXAMPLE.resolve("bump-mapping.tree");
  static final Path SCENE = EXAMPLE.resolve("scene.scene");
  static final RenderJob.Reference EXPERT =
      new RenderJob.Reference(EXAMPLE.resolve("expert.frag"), EXAMPLE.resolve("expert.vert"));
  static final Path NAIVE_DIR = Path.of("examples/space-free/view-space-bump");
  static final RenderJob.Reference NAIVE =
      new RenderJob.Reference(NAIVE_DIR.resolve("naive.frag"), NAIVE_DIR.resolve("naive.vert"));
  static final Set<String> ALL = Set.of("T2O", "O2W", "W2E");
  static final Set<String> RIGID = Set.of("O2W", "W2E");
  static final Path WORK = Path.of("render-tests/target/space-free/bump-mapping");

  @TempDir Path scratch;

  /** (a) The scene's declaration gives the expert's spaces; nothing declared gives eye space. */
  @Test
  void spacesAreTheExperts() {
    Diagnostics d = new Diagnostics();
    Scene scene = new SceneParser(d).read(SCENE);
    assertNotNull(scene, () -> SpaceFreeRenderTest.messages(d));
    assertEquals(ALL, scene.unitaryCodes(), "the example declares its frames and model rigid");
    WeaveResult declared = weave(SceneSpaces.declared(scene, null, d));
    assertEquals(
        Map.of("light", "O", "view", "O", "diffuse", "T", "specular", "T"),
        declared.spaces().spaces(),
        header(declared));
    assertEquals(ALL, declared.spaces().assumptions(), header(declared));
    // As the expert's: the fragment stage reads no tangent frame, but the light and view
    // vectors already in tangent space, taken there per vertex.
    ShaderInterface frag = declared.shaderInterface();
    assertEquals(List.of(), varyings(frag, "_O_NOR", "tan", "bin", "nor"), frag.toString());
    assertEquals(2, varyings(frag, "_T_VEC").size(), frag.toString());
    assertTrue(
        declared.vertex().glsl().contains("DirectionObjectToTangent@vertex-stage"),
        declared.vertex().glsl());

    WeaveResult none = weave(SceneSpaces.declared(scene, Set.of(), d));
    assertEquals(
        Map.of("light", "E", "view", "E", "diffuse", "E", "specular", "E"),
        none.spaces().spaces(),
        header(none));
    assertEquals(Set.of(), none.spaces().assumptions());
    assertEquals(List.of(), d.list().stream().filter(Diagnostic::isError).toList());
  }

  /** (b) The spaces follow what is declared, and the scene must keep the declaration. */
  @Test
  void spacesFollowTheDeclaration() throws IOException {
    // A rigid model and view, the tangent frames not declared: object space, the map's normal
    // taken there per pixel with the interpolated frame.
    WeaveResult rigid = weave(new SpaceModel(RIGID));
    assertEquals(
        Map.of("light", "O", "view", "O", "diffuse", "O", "specular", "O"),
        rigid.spaces().spaces(),
        header(rigid));
    assertEquals(RIGID, rigid.spaces().assumptions());
    assertEquals(
        3,
        varyings(rigid.shaderInterface(), "", "tan", "bin", "nor").size(),
        rigid.shaderInterface().toString());
    assertTrue(rigid.glsl().contains("coercion NormalTangentToObject"), rigid.glsl());

    // The tangent frames alone join tangent space to object space, not to the viewer.
    WeaveResult frames = weave(new SpaceModel(Set.of("T2O")));
    assertEquals(
        Map.of("light", "E", "view", "E", "diffuse", "E", "specular", "E"),
        frames.spaces().spaces(),
        header(frames));

    // A scaled model cannot be declared rigid; without the declaration, eye space.
    Diagnostics d = new Diagnostics();
    assertNull(new SceneParser(d).read(scaled("1.5", true)), "a scaled model declared unitary");
    List<Diagnostic> errors = d.list().stream().filter(Diagnostic::isError).toList();
    assertEquals(1, errors.size(), () -> SpaceFreeRenderTest.messages(d));
    assertEquals(DiagnosticCode.SCENE_BAD_VALUE, errors.get(0).code());
    assertTrue(
        errors.get(0).message().startsWith("'O2W' is declared unitary"), errors.get(0).message());
    Diagnostics ok = new Diagnostics();
    Scene undeclared = new SceneParser(ok).read(scaled("1.5", false));
    assertNotNull(undeclared, () -> SpaceFreeRenderTest.messages(ok));
    WeaveResult r = weave(SceneSpaces.declared(undeclared, null, ok));
    assertEquals(
        Map.of("light", "E", "view", "E", "diffuse", "E", "specular", "E"),
        r.spaces().spaces(),
        header(r));
    // The scaled scene's frames are still orthonormal: T2O may be declared, and is no help.
    assertNotNull(
        SceneSpaces.declared(undeclared, Set.of("T2O", "W2E"), ok),
        () -> SpaceFreeRenderTest.messages(ok));
    assertEquals(List.of(), ok.list().stream().filter(Diagnostic::isError).toList());
  }

  /** (c) Woven against the expert pair, in each of the three choices of spaces. */
  @Test
  void rendersLikeTheExpertPair() throws IOException {
    for (Set<String> unitary : List.of(ALL, RIGID, Set.<String>of())) {
      String what =
          unitary.isEmpty()
              ? "nothing declared"
              : String.join(",", unitary.stream().sorted().toList()) + " declared";
      String dir = unitary.equals(ALL) ? "tangent" : unitary.isEmpty() ? "eye" : "object";
      Diagnostics d = new Diagnostics();
      RenderJob.Outcome o =
          RenderJob.render(
              SpaceFreeRenderTest.WEAVER,
              TREE,
              SCENE,
              EXPERT,
              SpaceFreeRenderTest.OPTIONS.withUnitary(unitary),
              WORK.resolve(dir),
              d);
      assertNotNull(o, () -> SpaceFreeRenderTest.messages(d));
      assertEquals(
          List.of(),
          d.list().stream().filter(x -> x.code() != DiagnosticCode.SCENE_UNUSED).toList(),
          () -> "the scene gives both pairs everything: " + SpaceFreeRenderTest.messages(d));
      WeaveResult direct = weave(new SpaceModel(unitary));
      assertEquals(direct.spaces().spaces(), o.weave().spaces().spaces(), what);
      assertEquals(direct.spaces().assumptions(), o.weave().spaces().assumptions(), what);
      assertFalse(o.weave().spaces().spaces().isEmpty(), what);
      assertPictureAlike(
          o.woven().image(),
          o.reference().image(),
          "woven (" + what + ") and expert; shaders in " + WORK.resolve(dir));
    }
  }

  /**
   * The expert's tangent-space lighting assumes a rigid model. Scale it non-uniformly (declaring
   * nothing, as the scene must): the weaver lights in eye space and stays right, and the expert's
   * picture differs from it by far more than rounding.
   */
  @Test
  void theExpertIsWrongWhereItsAssumptionIs() throws IOException {
    Diagnostics d = new Diagnostics();
    RenderJob.Outcome o =
        RenderJob.render(
            SpaceFreeRenderTest.WEAVER,
            TREE,
            scaled("1,1.6,0.7", false),
            EXPERT,
            new RenderJob.Options(RenderJob.defaultHarness(), 96, 96, 1, true),
            WORK.resolve("scaled"),
            d);
    assertNotNull(o, () -> SpaceFreeRenderTest.messages(d));
    assertEquals(Set.of("E"), Set.copyOf(o.weave().spaces().spaces().values()));
    double max = SpaceFreeRenderTest.maxDifference(o.woven().image(), o.reference().image());
    assertTrue(
        max > 0.05,
        "a non-uniform scale should break tangent-space lighting; the"
            + " pictures differ by only "
            + max);
  }

  /** (3) The naive view-space pair, same scene, renders the expert's picture. */
  @Test
  void theNaiveViewSpacePairRendersTheExpertsPicture() throws IOException {
    Path naiveScene = NAIVE_DIR.resolve("scene.scene");
    assertEquals(
        Files.readString(SCENE),
        Files.readString(naiveScene),
        "view-space-bump's scene is a copy of bump-mapping's");
    Diagnostics d = new Diagnostics();
    RenderJob.Outcome naive =
        RenderJob.render(
            SpaceFreeRenderTest.WEAVER,
            TREE,
            naiveScene,
            NAIVE,
            SpaceFreeRenderTest.OPTIONS,
            WORK.resolve("naive"),
            d);
    assertNotNull(naive, () -> SpaceFreeRenderTest.messages(d));
    RenderJob.Outcome expert =
        RenderJob.render(
            SpaceFreeRenderTest.WEAVER,
            TREE,
            SCENE,
            EXPERT,
            SpaceFreeRenderTest.OPTIONS,
            WORK.resolve("expert"),
            d);
    assertNotNull(expert, () -> SpaceFreeRenderTest.messages(d));
    assertEquals(
        List.of(),
        d.list().stream().filter(x -> x.code() != DiagnosticCode.SCENE_UNUSED).toList(),
        () -> SpaceFreeRenderTest.messages(d));
    assertPictureAlike(
        naive.reference().image(),
        expert.reference().image(),
        "naive (eye space) and expert (tangent space)");
    // The woven shader in object space interpolates the frame as the naive pair does: the two
    // agree to float rounding.
    RenderJob.Outcome object =
        RenderJob.render(
            SpaceFreeRenderTest.WEAVER,
            TREE,
            naiveScene,
            NAIVE,
            SpaceFreeRenderTest.OPTIONS.withUnitary(RIGID),
            WORK.resolve("naive-object"),
            d);
    assertNotNull(object, () -> SpaceFreeRenderTest.messages(d));
    double max =
        SpaceFreeRenderTest.maxDifference(object.woven().image(), object.reference().image());
    assertTrue(max < 1e-4, "woven in object space and naive: " + max);
  }

  private static void assertPictureAlike(RenderedImage a, RenderedImage b, String what) {
    assertEquals(0, a.nonFiniteCount(), what);
    assertEquals(0, b.nonFiniteCount(), what);
    double max = SpaceFreeRenderTest.maxDifference(a, b);
    assertTrue(max <= 1.0 / 255, what + " differ by " + max + " (" + max * 255 + "/255)");
    assertTrue(
        SpaceFreeRenderTest.litPixels(a) > a.width() * a.height() / 10,
        "the torus fills the picture");
  }

  /** The example's scene with the model scaled, declaring its codes or nothing. */
  private Path scaled(String scale, boolean declare) throws IOException {
    List<String> lines = new ArrayList<>();
    for (String l : Files.readAllLines(SCENE)) {
      if (l.startsWith("unitary")) {
        if (declare) lines.add(l);
      } else {
        lines.add(l.startsWith("model ") ? l + " scale=" + scale : l);
      }
    }
    assertTrue(lines.stream().anyMatch(l -> l.contains("scale=" + scale)), "a model line");
    return Files.write(
        scratch.resolve(
            "bump-" + scale.replace(',', '_') + (declare ? "-declared" : "") + ".scene"),
        lines);
  }

  /** The varyings of {@code i} whose type ends with {@code typeSuffix} or that are named so. */
  private static List<String> varyings(ShaderInterface i, String typeSuffix, String... names) {
    Set<String> named = Set.of(names);
    return i.withRole(ShaderVariable.Role.VARYING).stream()
        .filter(
            v ->
                named.contains(v.name())
                    || !typeSuffix.isEmpty() && v.semanticType().endsWith(typeSuffix))
        .map(ShaderVariable::name)
        .toList();
  }

  private static WeaveResult weave(SpaceModel spaces) {
    assertNotNull(spaces);
    WeaveResult r =
        SpaceFreeRenderTest.WEAVER.weave(
            RenderJob.request(TREE, spaces, SpaceFreeRenderTest.OPTIONS));
    assertTrue(r.succeeded(), () -> r.errors().toString());
    assertNotNull(r.spaces());
    return r;
  }

  private static String header(WeaveResult r) {
    StringBuilder out = new StringBuilder();
    for (String l : r.glsl().split("\n", 14)) if (l.startsWith("//")) out.append('\n').append(l);
    return out.toString();
  }
}
