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
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicContainer;
import org.junit.jupiter.api.DynamicNode;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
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
 * Space-free examples against an expert's hand-written pair (space-free paper, Table 2: "the
 * transforms and spaces inferred by our compiler precisely match those used in the hand-written
 * examples"). For every {@code examples/space-free/NAME} with {@code NAME.tree}, {@code
 * scene.scene} (a rigid model declaring {@code unitary O2W,W2E}) and {@code expert.vert} + {@code
 * expert.frag} (object space, as an expert lights a rigid model; an example that also declares
 * {@code T2O} lights in tangent space: see {@link SpaceFreeBumpRenderTest}; refraction and parallax
 * mapping have spaces of their own: see {@link SpaceFreeTable2RenderTest}):
 *
 * <ol>
 *   <li>the spaces inferred with the scene's declaration are the expert's, object space for every
 *       space-free node; with nothing declared, eye space;
 *   <li>they follow the declaration: the same scene with a scaled model cannot declare O2W unitary
 *       (an error at the code), and without the declaration gives eye space;
 *   <li>the woven render, in the spaces chosen with and without the declaration, matches the expert
 *       pair's within 1/255 per channel with no non-finite pixel, under the Khronos validation
 *       layer; and where the expert's assumption is broken (a non-uniformly scaled model) the
 *       expert's picture is wrong and the woven one (eye space) is not.
 * </ol>
 *
 * The harness must be built (scripts/test builds it first); a missing harness fails.
 */
class SpaceFreeRenderTest {
  static final Path EXAMPLES = Path.of("examples/space-free");
  static final Weaver WEAVER = new Weaver(AtomLibrary.standard().library());
  static final RenderJob.Options OPTIONS =
      new RenderJob.Options(RenderJob.defaultHarness(), 0, 0, 1, true);

  /** The space an expert lights a rigid model in, and the one the safe default gives. */
  static final String EXPERT = "O";

  static final String SAFE = "E";

  @TempDir Path scratch;

  @TestFactory
  Stream<DynamicNode> spaceFreeExamplesMatchTheirExpertPairs() throws IOException {
    List<DynamicNode> out = new ArrayList<>();
    try (Stream<Path> dirs = Files.list(EXAMPLES)) {
      for (Path d : dirs.filter(Files::isDirectory).sorted().toList()) {
        String n = d.getFileName().toString();
        Path tree = d.resolve(n + ".tree");
        Path scene = d.resolve("scene.scene");
        Path vert = d.resolve("expert.vert");
        Path frag = d.resolve("expert.frag");
        if (!Files.exists(tree)
            || !Files.exists(scene)
            || !Files.exists(vert)
            || !Files.exists(frag)
            || declaresTangentFrames(scene)
            || SpaceFreeTable2RenderTest.EXAMPLES.contains(n)) {
          continue;
        }
        out.add(
            DynamicContainer.dynamicContainer(
                n,
                List.of(
                    DynamicTest.dynamicTest(
                        "spaces are the expert's", () -> expertSpaces(tree, scene)),
                    DynamicTest.dynamicTest(
                        "spaces follow the declaration", () -> declarationChanges(n, tree, scene)),
                    DynamicTest.dynamicTest(
                        "renders like the expert pair",
                        () -> rendersAlike(n, tree, scene, new RenderJob.Reference(frag, vert))),
                    DynamicTest.dynamicTest(
                        "the expert is wrong where its assumption is",
                        () ->
                            brokenAssumption(
                                n, tree, scene, new RenderJob.Reference(frag, vert))))));
      }
    }
    assertEquals(2, out.size(), "lambert and blinn-phong");
    return out.stream();
  }

  /**
   * An example that also declares its tangent frames orthonormal ({@code T2O}: bump mapping) is
   * expected to light in tangent space, not object space: {@link SpaceFreeBumpRenderTest}.
   */
  static boolean declaresTangentFrames(Path scene) throws IOException {
    return Files.readAllLines(scene).stream()
        .anyMatch(l -> l.strip().startsWith("unitary") && l.contains("T2O"));
  }

  /** (a) With the scene's unitary O2W,W2E: object space everywhere; with nothing: eye space. */
  private void expertSpaces(Path tree, Path scenePath) {
    Diagnostics d = new Diagnostics();
    Scene scene = new SceneParser(d).read(scenePath);
    assertNotNull(scene, () -> messages(d));
    assertEquals(
        Set.of("O2W", "W2E"), scene.unitaryCodes(), "the example declares its rigid model");
    WeaveResult declared = weave(tree, SceneSpaces.declared(scene, null, d));
    assertEquals(uniform(declared, EXPERT), declared.spaces().spaces(), header(declared));
    assertTrue(declared.spaces().spaces().size() >= 2);
    WeaveResult none = weave(tree, SceneSpaces.declared(scene, Set.of(), d));
    assertEquals(uniform(none, SAFE), none.spaces().spaces(), header(none));
    assertEquals(Set.of(), none.spaces().assumptions());
  }

  /**
   * (b) A scaled model cannot be declared rigid, and without the declaration lights in eye space.
   */
  private void declarationChanges(String name, Path tree, Path scenePath) throws IOException {
    Path scaled = scaled(name, scenePath, "1.5", true);
    Diagnostics d = new Diagnostics();
    assertNull(new SceneParser(d).read(scaled), "a scaled model declared unitary");
    List<Diagnostic> errors = d.list().stream().filter(Diagnostic::isError).toList();
    assertEquals(1, errors.size(), () -> messages(d));
    assertEquals(DiagnosticCode.SCENE_BAD_VALUE, errors.get(0).code());
    assertTrue(
        errors.get(0).message().startsWith("'O2W' is declared unitary"), errors.get(0).message());
    assertTrue(
        errors.get(0).sourceLine().strip().startsWith("unitary"), "positioned at the declaration");

    Diagnostics ok = new Diagnostics();
    Scene undeclared = new SceneParser(ok).read(scaled(name, scenePath, "1.5", false));
    assertNotNull(undeclared, () -> messages(ok));
    WeaveResult r = weave(tree, SceneSpaces.declared(undeclared, null, ok));
    assertEquals(uniform(r, SAFE), r.spaces().spaces(), header(r));
    // A command line may still declare W2E alone: the view is rigid, the model is not.
    WeaveResult world = weave(tree, SceneSpaces.declared(undeclared, Set.of("W2E"), ok));
    assertFalse(world.spaces().spaces().containsValue(EXPERT), header(world));
    assertEquals(List.of(), ok.list().stream().filter(Diagnostic::isError).toList());
  }

  /** (c) Woven against the expert pair, with the declaration and without, validation layer on. */
  private void rendersAlike(String name, Path tree, Path scene, RenderJob.Reference expert)
      throws IOException {
    for (Set<String> unitary : List.of(Set.<String>of("O2W", "W2E"), Set.<String>of())) {
      String what = unitary.isEmpty() ? "nothing declared" : "O2W,W2E declared";
      Diagnostics d = new Diagnostics();
      Path work =
          Path.of("render-tests/target/space-free")
              .resolve(name)
              .resolve(unitary.isEmpty() ? "eye" : "object");
      RenderJob.Outcome o =
          RenderJob.render(WEAVER, tree, scene, expert, OPTIONS.withUnitary(unitary), work, d);
      assertNotNull(o, () -> messages(d));
      assertEquals(
          List.of(),
          d.list().stream().filter(x -> x.code() != DiagnosticCode.SCENE_UNUSED).toList(),
          () -> "the scene gives both pairs everything: " + messages(d));
      // The render path wove with the declaration: the spaces a plain weave with it chooses.
      WeaveResult direct = weave(tree, new SpaceModel(unitary));
      assertEquals(direct.spaces().spaces(), o.weave().spaces().spaces(), what);
      assertEquals(direct.spaces().assumptions(), o.weave().spaces().assumptions(), what);
      assertEquals(unitary.isEmpty(), o.weave().spaces().assumptions().isEmpty(), what);
      RenderedImage a = o.woven().image();
      RenderedImage b = o.reference().image();
      assertEquals(0, a.nonFiniteCount(), what);
      assertEquals(0, b.nonFiniteCount(), what);
      double max = maxDifference(a, b);
      assertTrue(
          max <= 1.0 / 255,
          name
              + ", "
              + what
              + ": woven and expert differ by "
              + max
              + " ("
              + max * 255
              + "/255); woven shaders in "
              + work);
      assertTrue(litPixels(a) > a.width() * a.height() / 10, "the object fills the picture");
    }
  }

  /**
   * The expert's object-space lighting assumes a rigid model. Scale it non-uniformly (without
   * declaring anything, as the scene must): the weaver lights in eye space and stays right, so the
   * expert's picture now differs from the woven one by far more than rounding.
   */
  private void brokenAssumption(String name, Path tree, Path scenePath, RenderJob.Reference expert)
      throws IOException {
    Path scene = scaled(name, scenePath, "1,1.6,0.7", false);
    Diagnostics d = new Diagnostics();
    RenderJob.Outcome o =
        RenderJob.render(
            WEAVER,
            tree,
            scene,
            expert,
            new RenderJob.Options(RenderJob.defaultHarness(), 96, 96, 1, true),
            Path.of("render-tests/target/space-free").resolve(name).resolve("scaled"),
            d);
    assertNotNull(o, () -> messages(d));
    assertEquals(uniform(o.weave(), SAFE), o.weave().spaces().spaces());
    double max = maxDifference(o.woven().image(), o.reference().image());
    assertTrue(
        max > 0.05,
        name
            + ": a non-uniform scale should break object-space lighting;"
            + " the pictures differ by only "
            + max);
  }

  /** The example's scene with the model scaled, declaring O2W,W2E or nothing. */
  private Path scaled(String name, Path scene, String scale, boolean declare) throws IOException {
    List<String> lines = new ArrayList<>();
    for (String l : Files.readAllLines(scene)) {
      if (l.startsWith("unitary")) {
        if (declare) lines.add(l);
      } else {
        lines.add(l.startsWith("model ") ? l + " scale=" + scale : l);
      }
    }
    assertTrue(
        lines.stream().anyMatch(l -> l.contains("scale=" + scale)), "the scene has a model line");
    Path out =
        scratch.resolve(
            name + "-" + scale.replace(',', '_') + (declare ? "-declared" : "") + ".scene");
    return Files.write(out, lines);
  }

  private static WeaveResult weave(Path tree, SpaceModel spaces) {
    assertNotNull(spaces);
    WeaveResult r = WEAVER.weave(RenderJob.request(tree, spaces, OPTIONS));
    assertTrue(r.succeeded(), () -> r.errors().toString());
    assertNotNull(r.spaces());
    return r;
  }

  /** Every space-free node of {@code r} in {@code space}. */
  private static Map<String, String> uniform(WeaveResult r, String space) {
    Map<String, String> out = new LinkedHashMap<>();
    for (String node : r.spaces().spaces().keySet()) out.put(node, space);
    return out;
  }

  private static String header(WeaveResult r) {
    StringBuilder out = new StringBuilder();
    for (String l : r.glsl().split("\n", 12)) if (l.startsWith("//")) out.append('\n').append(l);
    return out.toString();
  }

  static double maxDifference(RenderedImage a, RenderedImage b) {
    assertEquals(a.rgba().length, b.rgba().length);
    double max = 0;
    for (int i = 0; i < a.rgba().length; i++)
      max = Math.max(max, Math.abs(a.rgba()[i] - b.rgba()[i]));
    return max;
  }

  /** Pixels brighter than the background (0.1, 0.1, 0.12) in some channel. */
  static int litPixels(RenderedImage img) {
    int lit = 0;
    float[] p = img.rgba();
    for (int i = 0; i < p.length; i += 4) {
      if (p[i] > 0.13 || p[i + 1] > 0.13 || p[i + 2] > 0.15) lit++;
    }
    return lit;
  }

  static String messages(Diagnostics d) {
    return String.join("\n", d.list().stream().map(Diagnostic::format).toList());
  }
}
