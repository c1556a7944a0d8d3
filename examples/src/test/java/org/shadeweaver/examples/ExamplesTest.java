package org.shadeweaver.examples;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.validate.GlslangValidator;

/**
 * Every example, woven in every profile: equal to its golden file, and accepted by
 * glslangValidator. Hand-written references ({@code reference.frag}, Vulkan GLSL) must validate
 * too.
 */
class ExamplesTest {
  private static final Weaver WEAVER = new Weaver(AtomLibrary.standard().library());
  private static final GlslangValidator GLSLANG = new GlslangValidator();

  @Test
  void thereAreExamples() throws IOException {
    assertFalse(Goldens.trees().isEmpty(), "no example trees found under " + Goldens.EXAMPLES);
  }

  @TestFactory
  Stream<DynamicTest> wovenOutputMatchesItsGoldenAndValidates() throws IOException {
    List<DynamicTest> tests = new ArrayList<>();
    for (Path tree : Goldens.trees()) {
      for (Profile profile : Profile.all()) {
        tests.add(
            DynamicTest.dynamicTest(
                Goldens.shown(tree) + " " + profile.name(),
                () -> {
                  // Woven from the path a user types at the repository root, which the header
                  // quotes.
                  WeaveResult r =
                      WEAVER.weave(
                          WeaveRequest.of(tree).withProfile(profile).withVertexStage(true));
                  assertTrue(r.succeeded(), () -> r.diagnostics().toString());
                  assertEquals(List.of(), r.errors());
                  GlslangValidator.Result check = GLSLANG.validate(r.glsl(), profile);
                  assertEquals(GlslangValidator.Status.ACCEPTED, check.status(), check.output());
                  GlslangValidator.Result vertex =
                      GLSLANG.validate(r.vertex().glsl(), profile, Stage.VERTEX);
                  assertEquals(GlslangValidator.Status.ACCEPTED, vertex.status(), vertex.output());
                  String failure = Goldens.check(Goldens.golden(tree, profile.name()), r.glsl());
                  String vertexFailure =
                      Goldens.check(
                          Goldens.golden(tree, profile.name(), "vert"), r.vertex().glsl());
                  if (failure != null || vertexFailure != null) {
                    fail(
                        (failure == null ? "" : failure + "\n")
                            + (vertexFailure == null ? "" : vertexFailure));
                  }
                }));
      }
    }
    return tests.stream();
  }

  @TestFactory
  Stream<DynamicTest> everyGoldenHasItsTree() throws IOException {
    List<DynamicTest> tests = new ArrayList<>();
    try (Stream<Path> all = Files.walk(Goldens.EXAMPLES)) {
      for (Path golden :
          all.filter(
                  p ->
                      p.getParent() != null
                          && p.getParent().getFileName().toString().equals("golden"))
              .toList()) {
        tests.add(
            DynamicTest.dynamicTest(
                Goldens.shown(golden),
                () -> {
                  String file = golden.getFileName().toString();
                  if (file.endsWith(".png")) {
                    // A golden image (render-tests): NAME.png beside the tree and its scene.
                    String name = file.substring(0, file.length() - 4);
                    assertTrue(
                        Files.exists(golden.getParent().getParent().resolve(name + ".tree")),
                        "no tree for " + file);
                    return;
                  }
                  String[] parts = file.split("\\.");
                  assertEquals(
                      3, parts.length, "golden files are NAME.PROFILE.frag or .vert: " + file);
                  assertTrue(parts[2].equals("frag") || parts[2].equals("vert"), file);
                  assertTrue(
                      Files.exists(golden.getParent().getParent().resolve(parts[0] + ".tree")),
                      "no tree for " + file);
                  assertTrue(Profile.named(parts[1]) != null, "unknown profile in " + file);
                }));
      }
    }
    return tests.stream();
  }

  @TestFactory
  Stream<DynamicTest> handWrittenReferencesValidate() throws IOException {
    List<DynamicTest> tests = new ArrayList<>();
    try (Stream<Path> dirs = Files.list(Goldens.EXAMPLES)) {
      for (Path dir : dirs.filter(Files::isDirectory).sorted().toList()) {
        Path reference = dir.resolve("reference.frag");
        if (!Files.exists(reference)) continue;
        tests.add(
            DynamicTest.dynamicTest(
                Goldens.shown(reference),
                () -> {
                  String text = Files.readString(reference, StandardCharsets.UTF_8);
                  GlslangValidator.Result check = GLSLANG.validate(text, Profile.VULKAN);
                  assertNull(
                      check.status() == GlslangValidator.Status.ACCEPTED ? null : check.output());
                }));
      }
    }
    return tests.stream();
  }
}
