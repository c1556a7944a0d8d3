package org.shadeweaver.examples;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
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
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.tree.Feature;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeParser;
import org.shadeweaver.validate.GlslangValidator;
import org.shadeweaver.validate.Reflection;

/** The gallery: woven against hand-written interfaces, effects against single files, the table. */
class GalleryTest {
  private static final Weaver WEAVER = new Weaver(AtomLibrary.standard().library());
  private static final GlslangValidator GLSLANG = new GlslangValidator();
  private static final Pattern VARYING =
      Pattern.compile(
          "layout\\s*\\(\\s*location\\s*=\\s*(\\d+)\\s*\\)\\s*in\\s+(\\w+)\\s+(\\w+)\\s*;");

  private static WeaveResult weave(Path tree) throws IOException {
    WeaveResult r =
        WEAVER.weave(WeaveRequest.of(tree).withProfile(Profile.VULKAN).withVertexStage(true));
    assertTrue(r.succeeded(), () -> r.diagnostics().toString());
    return r;
  }

  /**
   * The woven and hand-written shaders bind alike: glslang reflects the same uniforms with the same
   * offsets, types and bindings in both, and every varying the reference reads is one the woven
   * vertex stage writes, at the same location and type.
   */
  @TestFactory
  Stream<DynamicTest> wovenAndHandWrittenShadersShareOneInterface() throws IOException {
    List<DynamicTest> tests = new ArrayList<>();
    for (Path tree : Goldens.trees()) {
      Path reference = tree.getParent().resolve("reference.frag");
      if (!Files.exists(reference)) continue;
      tests.add(
          DynamicTest.dynamicTest(
              Goldens.shown(reference),
              () -> {
                WeaveResult r = weave(tree);
                String hand = Files.readString(reference, StandardCharsets.UTF_8);
                Reflection woven = GLSLANG.reflect(r.glsl(), Stage.FRAGMENT);
                Reflection written = GLSLANG.reflect(hand, Stage.FRAGMENT);
                assertNotNull(woven);
                assertNotNull(written, "the reference compiles");
                assertEquals(woven.uniforms(), written.uniforms());
                Map<String, ShaderVariable> provided = new LinkedHashMap<>();
                for (ShaderVariable v :
                    r.vertex().shaderInterface().withRole(ShaderVariable.Role.VARYING)) {
                  provided.put(v.name(), v);
                }
                Matcher m = VARYING.matcher(hand);
                while (m.find()) {
                  ShaderVariable v = provided.get(m.group(3));
                  assertNotNull(
                      v, "the woven vertex stage provides no varying '" + m.group(3) + "'");
                  assertEquals(
                      v.location(), Integer.parseInt(m.group(1)), m.group(3) + " location");
                  assertEquals(v.glslType(), m.group(2), m.group(3) + " type");
                }
              }));
    }
    assertFalse(tests.isEmpty());
    return tests.stream();
  }

  /**
   * Bumpy glass built from effect files (import, merge) weaves to the single-file tree's shader;
   * the only differences are the tree path in the header and the node names in comments
   * ('parallax.normals' against 'normals').
   */
  @Test
  void bumpyGlassFromEffectsEqualsTheSingleFileTree() throws IOException {
    Path dir = Goldens.EXAMPLES.resolve("bumpy-glass");
    for (Profile p : Profile.all()) {
      String effects =
          withoutNames(
              WEAVER.weave(WeaveRequest.of(dir.resolve("bumpy-glass.tree")).withProfile(p)).glsl());
      String single =
          withoutNames(
              WEAVER
                  .weave(WeaveRequest.of(dir.resolve("bumpy-glass-single.tree")).withProfile(p))
                  .glsl());
      assertEquals(single, effects, p.name());
    }
  }

  private static String withoutNames(String glsl) {
    assertNotNull(glsl);
    return glsl.replaceFirst("woven from \\S+", "woven from TREE")
        .replaceAll("node '[^']*'", "node NAME");
  }

  /** examples/README.md lists every example with its features and line counts, up to date. */
  @Test
  void theGalleryTableIsUpToDate() throws IOException {
    Path readme = Goldens.EXAMPLES.resolve("README.md");
    String text = Files.readString(readme, StandardCharsets.UTF_8);
    Pattern row =
        Pattern.compile(
            "(?m)^\\| \\[(\\S+)]\\((\\S+)/\\) \\| ([^|]*) \\| ([^|]*) \\| ([^|]*) \\| ([^|]*) \\|$");
    Matcher m = row.matcher(text);
    StringBuilder updated = new StringBuilder();
    Set<String> listed = new LinkedHashSet<>();
    List<String> problems = new ArrayList<>();
    while (m.find()) {
      String name = m.group(1);
      listed.add(name);
      Path dir = Goldens.EXAMPLES.resolve(name);
      Path tree = dir.resolve(name + ".tree");
      String features = Files.exists(tree) ? String.join(", ", features(tree)) : "(reference only)";
      String woven =
          Files.exists(tree) ? String.valueOf(lines(Goldens.golden(tree, "glsl110"))) : "-";
      Path ref = dir.resolve("reference.frag");
      String hand = Files.exists(ref) ? String.valueOf(lines(ref)) : "-";
      String expected =
          "| ["
              + name
              + "]("
              + name
              + "/) | "
              + m.group(3).strip()
              + " | "
              + features
              + " | "
              + woven
              + " | "
              + hand
              + " |";
      if (!expected.equals(m.group(0)))
        problems.add("expected: " + expected + "\n   found: " + m.group(0));
      m.appendReplacement(updated, Matcher.quoteReplacement(expected));
    }
    m.appendTail(updated);
    try (Stream<Path> dirs = Files.list(Goldens.EXAMPLES)) {
      for (Path d : dirs.filter(Files::isDirectory).toList()) {
        String n = d.getFileName().toString();
        if (Files.exists(d.resolve("README.md"))
            && !n.equals("effects")
            && !n.equals("tool")
            && !listed.contains(n)) {
          problems.add("examples/README.md has no row for " + n);
        }
      }
    }
    if (problems.isEmpty()) return;
    if (Goldens.UPDATE) {
      Files.writeString(readme, updated.toString(), StandardCharsets.UTF_8);
      fail("rewrote examples/README.md (-Dweaver.update=true): " + problems);
    }
    fail(String.join("\n", problems) + "\n(run with -Dweaver.update=true to rewrite the counts)");
  }

  private static List<String> features(Path tree) throws IOException {
    Diagnostics d = new Diagnostics();
    ShadeTree t =
        new TreeParser(d)
            .parse(new SourceFile(tree.toString(), Files.readString(tree, StandardCharsets.UTF_8)));
    Set<String> names = new LinkedHashSet<>();
    for (Feature f : t.features()) names.add(f.name());
    return new ArrayList<>(names);
  }

  private static long lines(Path file) throws IOException {
    try (Stream<String> l = Files.lines(file)) {
      return l.count();
    }
  }
}
