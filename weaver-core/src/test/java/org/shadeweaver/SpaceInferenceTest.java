package org.shadeweaver;

import static org.junit.jupiter.api.Assertions.assertEquals;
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
import org.junit.jupiter.api.Test;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.space.Cost;
import org.shadeweaver.space.CostOrder;
import org.shadeweaver.space.SpaceChoice;
import org.shadeweaver.space.SpaceModel;

/**
 * Space inference (space-free paper): the spaces chosen follow what the application declares
 * unitary, and the choice is the cheapest of all assignments of spaces, woven and costed one by one
 * (brute force) on every space-free example and on trees that mix fixed and free atoms.
 */
class SpaceInferenceTest {
  private static final AtomLibrary STANDARD = Fixtures.standard();
  private static final List<Set<String>> DECLARATIONS =
      List.of(Set.of(), Set.of("W2E"), Set.of("O2W", "W2E"), Set.of("T2O", "O2W", "W2E"));
  private static final String MIXED =
      """
      node n = NormalMap
      node l = FreeLightVector
      node d = FreeLambert
      n -> d
      l -> d
      """;
  private static final String FIXED_AND_FREE =
      """
      node light = LightVector
      node d = FreeLambert
      light -> d
      """;

  /** Lambert on the mesh normal: in tangent space, the frame's own normal (0, 0, 1). */
  private static final String MESH_NORMAL_LAMBERT =
      """
      node light = FreeLightVector
      node d = FreeLambert
      light -> d
      """;

  private static WeaveResult weave(String path, String tree, Set<String> unitary) {
    return weave(path, tree, unitary, false);
  }

  /** Both stages woven, for the tests that read the vertex stage too. */
  private static WeaveResult weaveBoth(String path, String tree, Set<String> unitary) {
    return weave(path, tree, unitary, true);
  }

  private static WeaveResult weave(
      String path, String tree, Set<String> unitary, boolean vertexStage) {
    WeaveResult r =
        new Weaver(STANDARD)
            .weave(
                WeaveRequest.of(path, tree)
                    .withProfile(Profile.VULKAN)
                    .withVertexStage(vertexStage)
                    .withSpaces(new SpaceModel(unitary)));
    assertTrue(r.succeeded(), () -> Fixtures.messages(r.diagnostics()));
    return r;
  }

  private static String lambert() throws IOException {
    return Files.readString(Path.of("../examples/space-free/lambert/lambert.tree"));
  }

  @Test
  void lambertRunsInEyeSpaceUnlessTheModelIsDeclaredRigid() throws IOException {
    SpaceChoice safe = weave("l.tree", lambert(), Set.of()).spaces();
    assertEquals("E", safe.spaces().get("diffuse"));
    assertEquals(Set.of(), safe.assumptions());
    SpaceChoice rigid = weave("l.tree", lambert(), Set.of("O2W", "W2E")).spaces();
    assertEquals("O", rigid.spaces().get("diffuse"));
    assertEquals("O", rigid.spaces().get("light"));
    assertEquals(Set.of("O2W", "W2E"), rigid.assumptions());
    // Only the view rigid: world space, one transform fewer per vertex than eye space.
    assertEquals("W", weave("l.tree", lambert(), Set.of("W2E")).spaces().spaces().get("diffuse"));
  }

  @Test
  void theLightVectorRunsPerVertexAndTheHeaderSaysWhatWasChosen() throws IOException {
    WeaveResult r = weave("l.tree", lambert(), Set.of("O2W", "W2E"));
    assertEquals(Set.of("light"), r.spaces().perVertex());
    assertTrue(r.glsl().contains("//   node 'light': object space (O), per vertex\n"), r.glsl());
    assertTrue(r.glsl().contains("//   node 'diffuse': object space (O), per pixel\n"), r.glsl());
    assertTrue(r.glsl().contains("// Unitary transforms assumed: O2W, W2E\n"), r.glsl());
    assertTrue(r.glsl().contains("in VEC3_BND_O_VEC toLight_light;"), r.glsl());
    // The interface carries the choice (weave --interface writes it as JSON).
    SpaceChoice carried = r.shaderInterface().spaceChoice();
    assertEquals(java.util.Map.of("diffuse", "O", "light", "O"), carried.spaces());
    assertEquals(r.spaces().cost(), carried.cost());
  }

  @Test
  void bumpMappingLightsInTangentSpaceWithLAndVTakenThereBeforeInterpolation() throws IOException {
    String tree =
        Files.readString(Path.of("../examples/space-free/bump-mapping/bump-mapping.tree"));
    WeaveResult r = weaveBoth("b.tree", tree, Set.of("T2O", "O2W", "W2E"));
    assertEquals("T", r.spaces().spaces().get("diffuse"));
    assertEquals("T", r.spaces().spaces().get("specular"));
    assertEquals("O", r.spaces().spaces().get("light"));
    String vertex = r.vertex().glsl();
    assertTrue(vertex.contains("out VEC3_BND_T_VEC toLight_light_t;"), vertex);
    assertTrue(vertex.contains("coercion DirectionObjectToTangent@vertex-stage"), vertex);
    assertTrue(r.glsl().contains("in VEC3_NZ_BND_T_VEC toEye_view_t;"), r.glsl());
    // Without an orthonormal frame declared, tangent space has the wrong metric: object space.
    SpaceChoice rigidOnly = weave("b.tree", tree, Set.of("O2W", "W2E")).spaces();
    assertEquals("O", rigidOnly.spaces().get("diffuse"));
  }

  @Test
  void refractionRefractsInWorldSpaceWhereTheCubeMapIsUnlessTheViewIsNotRigid() throws IOException {
    String tree = Files.readString(Path.of("../examples/space-free/refraction/refraction.tree"));
    // The lookup wants a world-space direction: refracting in object space would cost a
    // per-pixel transform of the result, so a rigid model gains nothing over world space.
    for (Set<String> unitary : List.of(Set.of("O2W", "W2E"), Set.of("W2E"))) {
      WeaveResult r = weave("r.tree", tree, unitary);
      assertEquals(Map.of("incoming", "W", "refr", "W"), r.spaces().spaces(), r.glsl());
      // A rigid model also takes the mesh normal to world space by the model matrix itself.
      assertEquals(unitary, r.spaces().assumptions());
      assertTrue(r.spaces().perVertex().contains("incoming"));
      assertTrue(!r.glsl().contains("coercion DirectionObjectToWorld"), r.glsl());
    }
    for (Set<String> unitary : List.of(Set.<String>of(), Set.of("O2W"))) {
      WeaveResult r = weave("r.tree", tree, unitary);
      assertEquals(Map.of("incoming", "E", "refr", "E"), r.spaces().spaces(), r.glsl());
      // Eye space: the refracted direction goes back to world space per pixel for the lookup.
      assertTrue(r.glsl().contains("coercion DirectionEyeToWorld"), r.glsl());
    }
  }

  @Test
  void parallaxMappingLightsInTangentSpaceAndNoTransformEntersTheMarch() throws IOException {
    String tree =
        Files.readString(Path.of("../examples/space-free/parallax-mapping/parallax-mapping.tree"));
    WeaveResult all = weaveBoth("p.tree", tree, Set.of("T2O", "O2W", "W2E"));
    assertEquals(
        Map.of("view", "O", "light", "O", "diffuse", "T", "specular", "T"),
        all.spaces().spaces(),
        all.glsl());
    // The march reads the view vector already in tangent space, taken there per vertex; the
    // fragment stage reads no frame, no object-space copy of the view vector, and transforms
    // nothing (every coercion it has is a normalization or a colour conversion).
    String frag = all.glsl();
    assertTrue(frag.contains("in VEC3_NZ_BND_T_VEC toEye_view_t;"), frag);
    assertTrue(!frag.contains("in VEC3_O_VEC"), frag);
    assertTrue(!frag.contains("ToTangent") && !frag.contains("ToObject"), frag);
    String march = frag.substring(frag.indexOf("for (int i = 0;"), frag.indexOf("NormalMap, node"));
    assertTrue(!march.contains("coercion"), march);
    assertTrue(all.vertex().glsl().contains("DirectionObjectToTangent@vertex-stage"));
    // Less declared: the lighting follows the metric, the march stays in tangent space.
    assertEquals("O", weave("p.tree", tree, Set.of("O2W", "W2E")).spaces().spaces().get("diffuse"));
    assertEquals("W", weave("p.tree", tree, Set.of("W2E")).spaces().spaces().get("specular"));
    assertEquals("E", weave("p.tree", tree, Set.of()).spaces().spaces().get("diffuse"));
    assertEquals("E", weave("p.tree", tree, Set.of("T2O")).spaces().spaces().get("diffuse"));
  }

  @Test
  void aUnitNormalStaysUnitThroughAUnitaryTransformOnly() {
    String tree = "node d = FreeLambert\nnode n = NormalMap\nn -> d\n";
    // Tangent-space normal into world space: renormalized unless T2O and O2W are unitary.
    String general = weave("t.tree", tree, Set.of("W2E")).glsl();
    String rigid = weave("t.tree", tree, Set.of("T2O", "O2W", "W2E")).glsl();
    assertTrue(general.contains("coercion NormalizeNormal"), general);
    assertTrue(rigid.contains("node 'd': tangent space (T)"), rigid);
  }

  @Test
  void aUnitaryTransformTakesANormalByItsOwnMatrix() throws IOException {
    // Space-free paper, 2.2: a normal goes by the inverse transpose, which for a unitary matrix is
    // the matrix itself; so a rigid model needs no normal matrix (one uniform fewer to read).
    String tree = Files.readString(Path.of("../examples/space-free/refraction/refraction.tree"));
    for (Set<String> unitary : List.of(Set.of("O2W", "W2E"), Set.of("W2E"))) {
      WeaveResult r = weaveBoth("r.tree", tree, unitary);
      String vert = r.vertex().glsl();
      boolean rigid = unitary.contains("O2W");
      assertEquals(rigid, vert.contains("coercion NormalObjectToWorld@unitary"), vert);
      assertEquals(!rigid, vert.contains("matNorO2W"), vert);
      assertEquals(rigid, vert.contains("nor4_w = matO2W * nor4_o;"), vert);
    }
    // Only the weaver asks for the unitary form: a weave's own variant list cannot.
    String asked =
        new Weaver(STANDARD)
            .weave(
                WeaveRequest.of("r.tree", tree)
                    .withProfile(Profile.VULKAN)
                    .withVertexStage(true)
                    .withVariants(List.of("unitary"))
                    .withSpaces(new SpaceModel(Set.of("W2E"))))
            .vertex()
            .glsl();
    assertTrue(asked.contains("matNorO2W") && !asked.contains("@unitary"), asked);
  }

  @Test
  void theFrameNormalIsAConstantInTangentSpaceWhenTheFrameIsDeclaredOrthonormal() {
    // Space-free paper, 2.4: the frame's basis vectors are constants in it, not interpolated, and
    // a dot product with one is a component (glslang and the driver fold dot((0, 0, 1), l)).
    WeaveResult r = weave("frame.tree", MESH_NORMAL_LAMBERT, Set.of("T2O", "O2W", "W2E"));
    assertEquals("T", r.spaces().spaces().get("d"), r.glsl());
    assertTrue(r.glsl().contains("normal = vec3(0.0, 0.0, 1.0);"), r.glsl());
    assertTrue(
        r.shaderInterface().variables().stream().noneMatch(v -> v.name().startsWith("meshNormal")),
        r.glsl());
    // The cheapest per pixel: only the light vector is renormalized.
    assertEquals(1, r.glsl().split("coercion Normalize", -1).length - 1, r.glsl());
    // Without T2O the frame may be skewed: no constant, the normal is interpolated.
    for (Set<String> unitary : List.of(Set.of("O2W", "W2E"), Set.<String>of())) {
      WeaveResult skewed = weave("frame.tree", MESH_NORMAL_LAMBERT, unitary);
      assertTrue(!skewed.glsl().contains("vec3(0.0, 0.0, 1.0)"), skewed.glsl());
      assertTrue(
          skewed.shaderInterface().variables().stream()
              .anyMatch(v -> v.name().startsWith("meshNormal")),
          skewed.glsl());
    }
  }

  @Test
  void theChoiceIsTheCheapestOfEveryAssignmentWovenOneByOne() throws IOException {
    Map<String, String> trees = new LinkedHashMap<>();
    try (Stream<Path> files = Files.walk(Path.of("../examples/space-free"))) {
      for (Path p : files.filter(f -> f.toString().endsWith(".tree")).sorted().toList()) {
        trees.put(p.toString(), Files.readString(p));
      }
    }
    for (String name :
        List.of("lambert", "blinn-phong", "bump-mapping", "refraction", "parallax-mapping")) {
      assertTrue(
          trees.containsKey("../examples/space-free/" + name + "/" + name + ".tree"),
          () -> name + " is among the trees compared: " + trees.keySet());
    }
    trees.put("mixed.tree", MIXED);
    trees.put("fixed-and-free.tree", FIXED_AND_FREE);
    trees.put("mesh-normal-lambert.tree", MESH_NORMAL_LAMBERT);
    int compared = 0;
    for (var tree : trees.entrySet()) {
      for (Set<String> unitary : DECLARATIONS) {
        compared += checkAgainstBruteForce(tree.getKey(), tree.getValue(), unitary);
      }
    }
    assertTrue(compared > 20, "brute force compared " + compared + " assignments");
  }

  /** Weaves every assignment of the candidates; none may cost less than the choice. */
  private static int checkAgainstBruteForce(String path, String tree, Set<String> unitary) {
    WeaveResult chosen = weave(path, tree, unitary);
    SpaceChoice choice = chosen.spaces();
    List<Map<String, String>> all = assignments(choice.candidates());
    Weaver weaver = new Weaver(STANDARD);
    WeaveRequest request =
        WeaveRequest.of(path, tree)
            .withProfile(Profile.VULKAN)
            .withVertexStage(true)
            .withSpaces(new SpaceModel(unitary));
    long introduced = newUniforms(weaver.weave(request));
    for (Map<String, String> a : all) {
      WeaveResult r = weaver.weave(request, a);
      // An assignment that needs a made-up uniform (no coercion reaches its space) computes
      // something else; it is no alternative.
      if (!r.succeeded() || newUniforms(r) > introduced) continue;
      Cost other = r.spaces().cost();
      assertTrue(
          CostOrder.LEXICOGRAPHIC.compare(other, choice.cost()) >= 0,
          () ->
              path
                  + " with "
                  + unitary
                  + ": "
                  + a
                  + " costs "
                  + other
                  + ", less than the choice "
                  + choice.spaces()
                  + " at "
                  + choice.cost());
    }
    return all.size();
  }

  private static long newUniforms(WeaveResult r) {
    return r.diagnostics().stream()
        .filter(d -> d.code() == org.shadeweaver.source.DiagnosticCode.WEAVE_NEW_UNIFORM)
        .count();
  }

  private static List<Map<String, String>> assignments(Map<String, List<String>> candidates) {
    List<Map<String, String>> out = new ArrayList<>();
    out.add(new LinkedHashMap<>());
    for (var e : candidates.entrySet()) {
      List<Map<String, String>> next = new ArrayList<>();
      for (Map<String, String> partial : out) {
        for (String space : e.getValue()) {
          Map<String, String> m = new LinkedHashMap<>(partial);
          m.put(e.getKey(), space);
          next.add(m);
        }
      }
      out = next;
    }
    return out;
  }
}
