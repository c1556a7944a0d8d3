package org.shadeweaver.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.networknt.schema.JsonSchema;
import com.networknt.schema.JsonSchemaFactory;
import com.networknt.schema.SpecVersion;
import com.networknt.schema.ValidationMessage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;

/**
 * {@code weaver explain --json} on every example tree validates against docs/explain.schema.json,
 * and says what the weaver did: which parent, global or new uniform each input reads, through which
 * coercions, the runner-up and why it lost, and the space chosen for space-free nodes.
 */
class ExplainTest {
  private static final ObjectMapper JSON = new ObjectMapper();
  private static final Path SCHEMA = Path.of("../docs/explain.schema.json");

  private static JsonNode explain(String... args) {
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    ByteArrayOutputStream err = new ByteArrayOutputStream();
    List<String> all = new ArrayList<>(List.of("explain", "--json"));
    all.addAll(List.of(args));
    int code =
        Main.run(
            all.toArray(String[]::new),
            new PrintStream(out, true, StandardCharsets.UTF_8),
            new PrintStream(err, true, StandardCharsets.UTF_8));
    assertEquals(Main.OK, code, err.toString(StandardCharsets.UTF_8));
    try {
      return JSON.readTree(out.toString(StandardCharsets.UTF_8));
    } catch (IOException e) {
      throw new AssertionError("explain --json printed no JSON", e);
    }
  }

  private static JsonSchema schema() throws IOException {
    try (InputStream in = Files.newInputStream(SCHEMA)) {
      return JsonSchemaFactory.getInstance(SpecVersion.VersionFlag.V202012).getSchema(in);
    }
  }

  @TestFactory
  Stream<DynamicTest> everyExampleValidatesAgainstTheSchema() throws IOException {
    JsonSchema schema = schema();
    List<Path> trees;
    try (Stream<Path> walk = Files.walk(Path.of("../examples"))) {
      trees =
          walk.filter(p -> p.toString().endsWith(".tree"))
              .filter(p -> Files.exists(p.resolveSibling("scene.scene")))
              .sorted()
              .toList();
    }
    assertFalse(trees.isEmpty());
    return trees.stream()
        .map(
            tree ->
                DynamicTest.dynamicTest(
                    tree.toString(),
                    () -> {
                      JsonNode j = explain(tree.toString());
                      Set<ValidationMessage> errors = schema.validate(j);
                      assertTrue(errors.isEmpty(), tree + ": " + errors);
                      assertTrue(j.get("stages").size() >= 1);
                    }));
  }

  @Test
  void theSchemaRejectsWhatTheCommandNeverWrites() throws IOException {
    JsonSchema schema = schema();
    JsonNode ok = explain("../examples/lambert/lambert.tree");
    assertTrue(schema.validate(ok).isEmpty());
    com.fasterxml.jackson.databind.node.ObjectNode broken = ok.deepCopy();
    ((com.fasterxml.jackson.databind.node.ObjectNode)
            broken.get("stages").get(0).get("nodes").get(0).get("inputs").get(0))
        .put("source", "guessed");
    assertFalse(schema.validate(broken).isEmpty(), "an unknown link source fails the schema");
  }

  private static JsonNode node(JsonNode explained, String stage, String treeId) {
    for (JsonNode s : explained.get("stages")) {
      if (!s.get("stage").asText().equals(stage)) continue;
      for (JsonNode n : s.get("nodes")) if (treeId.equals(n.get("tree").asText(null))) return n;
    }
    throw new AssertionError("no node '" + treeId + "' in the " + stage + " stage");
  }

  private static JsonNode input(JsonNode node, String param) {
    for (JsonNode i : node.get("inputs")) if (i.get("param").asText().equals(param)) return i;
    throw new AssertionError("no input '" + param + "' in " + node);
  }

  @Test
  void lambertsLinksAndCoercionPaths() {
    JsonNode j = explain("../examples/lambert/lambert.tree");
    JsonNode diffuse = node(j, "fragment", "diffuse");
    JsonNode toLight = input(diffuse, "toLight");
    assertEquals("parent", toLight.get("source").asText());
    assertEquals("light", toLight.get("chosen").get("node").asText());
    JsonNode step = toLight.get("chosen").get("steps").get(0);
    assertEquals("NormalizeBoundedDirection", step.get("coercion").asText());
    assertEquals("VEC3_U_W_VEC", step.get("to").asText());
    assertEquals(step.get("cost").asInt(), toLight.get("chosen").get("cost").asInt());

    JsonNode normal = input(diffuse, "normal");
    assertEquals("default-global", normal.get("source").asText());
    assertEquals("nor", normal.get("chosen").get("port").asText());
    assertTrue(normal.get("chosen").get("node").isNull());
    int sum = 0;
    String from = normal.get("chosen").get("type").asText();
    for (JsonNode s : normal.get("chosen").get("steps")) {
      assertEquals(from, s.get("from").asText(), "each step starts where the last ended");
      from = s.get("to").asText();
      sum += s.get("cost").asInt();
    }
    assertEquals("VEC3_U_W_NOR", from);
    assertEquals(sum, normal.get("chosen").get("cost").asInt());
    assertEquals("light", normal.get("unreachable").get(0).get("node").asText());
  }

  @Test
  void aRunnerUpAndWhyItLost() {
    // Blinn-Phong's sum (AddRgb) has two parents of one type: the first arrow decides the first
    // input, the parent already linked loses the second.
    JsonNode sum = node(explain("../examples/blinn-phong/blinn-phong.tree"), "fragment", "sum");
    JsonNode a = input(sum, "rgbA");
    assertEquals("diffuse", a.get("chosen").get("node").asText());
    assertEquals("specular", a.get("runnerUp").get("node").asText());
    assertTrue(a.get("reason").asText().contains("order of the arrows"), a.toString());
    JsonNode b = input(sum, "rgbB");
    assertEquals("specular", b.get("chosen").get("node").asText());
    assertEquals("diffuse", b.get("runnerUp").get("node").asText());
    assertTrue(b.get("reason").asText().contains("already feeds"), b.toString());
  }

  @Test
  void theCheaperPathWinsAndTheReasonSaysSo() {
    // With two parents, one fitting as it is and one needing a normalization, the longer path
    // loses on its length.
    JsonNode j = explain("src/test/resources/trees/explain-two-lights.tree");
    JsonNode toLight = input(node(j, "fragment", "diffuse"), "toLight");
    assertEquals("unit", toLight.get("chosen").get("node").asText());
    assertEquals(0, toLight.get("chosen").get("steps").size());
    assertEquals("raw", toLight.get("runnerUp").get("node").asText());
    assertTrue(
        toLight.get("reason").asText().startsWith("a longer coercion path"), toLight.toString());
  }

  @Test
  void spaceFreeNodesSayTheirSpaceAndStage() {
    JsonNode j = explain("../examples/space-free/lambert/lambert.tree");
    JsonNode diffuse = node(j, "fragment", "diffuse");
    JsonNode space = diffuse.get("space");
    assertNotNull(space);
    assertEquals("E", space.get("chosen").asText());
    assertEquals("pixel", diffuse.get("frequency").asText());
    JsonNode light = node(j, "vertex", "light");
    assertEquals("vertex", light.get("frequency").asText());
    assertTrue(light.get("space").get("perVertex").asBoolean());
    assertTrue(node(j, "fragment", "diffuse").get("inputs").size() >= 3);
    assertTrue(
        node(explain("../examples/lambert/lambert.tree"), "fragment", "diffuse")
            .get("space")
            .isNull());
  }
}
