package org.shadeweaver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.emit.SourceMap;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.SourceLine;
import org.shadeweaver.validate.GlslangValidator;

/**
 * An error glslang finds in an atom's body is the atom's: each tree of {@code
 * bad-input/atom-bodies} weaves (the atoms load cleanly), real glslang rejects the shader in every
 * profile, and the errors come back at the lines of the tree's atom file marked {@code
 * expect-error}, as bad input, quoting the atom line. The source map itself maps every body line of
 * every woven example to the line of its atom file.
 */
class AtomBodyErrorTest {
  static final Path FOLDER = BadInputTest.FOLDER.resolve("atom-bodies");

  @TestFactory
  Stream<DynamicTest> bodyErrorsAreReportedAtTheAtomFile() throws IOException {
    AtomLibrary.Loaded loaded = AtomLibrary.load(List.of(FOLDER));
    assertFalse(loaded.hasErrors(), () -> Fixtures.messages(loaded.diagnostics()));
    List<Path> trees;
    try (Stream<Path> files = Files.list(FOLDER)) {
      trees = files.filter(p -> p.toString().endsWith(".tree")).sorted().toList();
    }
    assertFalse(trees.isEmpty());
    List<DynamicTest> tests = new ArrayList<>();
    for (Path tree : trees) {
      String name = tree.getFileName().toString().replace(".tree", "");
      Path atomFile = FOLDER.resolve(name + ".atom");
      for (Profile profile : List.of(Profile.GLSL110, Profile.GLSL330, Profile.VULKAN)) {
        tests.add(
            DynamicTest.dynamicTest(
                name + " " + profile.name(),
                () -> {
                  WeaveResult r =
                      new Weaver(loaded.library())
                          .weave(WeaveRequest.of(tree).withProfile(profile));
                  assertTrue(r.succeeded(), () -> Fixtures.messages(r.diagnostics()));
                  GlslangValidator.Result check =
                      new GlslangValidator().validate(r.glsl(), profile, Stage.FRAGMENT);
                  assertEquals(GlslangValidator.Status.REJECTED, check.status(), check.output());
                  List<Diagnostic> errors =
                      GlslangValidator.bodyErrors(
                          r.glsl(), check.output(), r.sourceMap(), "fragment shader");
                  List<String> got =
                      errors.stream()
                          .map(
                              e ->
                                  e.code().code()
                                      + "@"
                                      + Path.of(e.position().path()).getFileName()
                                      + ":"
                                      + e.position().line())
                          .toList();
                  List<String> want =
                      BadInputTest.expected(atomFile).stream()
                          .map(s -> s.replace("@", "@" + atomFile.getFileName() + ":"))
                          .toList();
                  assertEquals(want, got, check.output());
                  for (Diagnostic e : errors) {
                    assertEquals(DiagnosticCode.Category.BAD_INPUT, e.code().category());
                    List<String> lines = Files.readAllLines(atomFile);
                    assertEquals(lines.get(e.position().line() - 1), e.sourceLine());
                    assertTrue(e.position().column() >= 1, e.format());
                    assertTrue(e.format().contains("^"), e.format());
                  }
                }));
      }
    }
    return tests.stream();
  }

  @Test
  void anUndeclaredNameIsPointedAtItsColumn() {
    AtomLibrary library = AtomLibrary.load(List.of(FOLDER)).library();
    WeaveResult r =
        new Weaver(library).weave(WeaveRequest.of(FOLDER.resolve("body-undeclared.tree")));
    GlslangValidator.Result check = new GlslangValidator().validate(r.glsl(), Profile.GLSL110);
    Diagnostic e =
        GlslangValidator.bodyErrors(r.glsl(), check.output(), r.sourceMap(), "fragment shader")
            .get(0);
    assertEquals("tinted = t * brightness;".indexOf("brightness") + 1, e.position().column());
    assertTrue(e.message().contains("undeclared identifier"), e.message());
  }

  @Test
  void aMissingSemicolonIsPointedAtTheEndOfItsLine() {
    AtomLibrary library = AtomLibrary.load(List.of(FOLDER)).library();
    WeaveResult r = new Weaver(library).weave(WeaveRequest.of(FOLDER.resolve("body-syntax.tree")));
    GlslangValidator.Result check = new GlslangValidator().validate(r.glsl(), Profile.GLSL110);
    Diagnostic e =
        GlslangValidator.bodyErrors(r.glsl(), check.output(), r.sourceMap(), "fragment shader")
            .get(0);
    assertEquals("color = vec4(gray, gray, gray, 1.0)".length() + 1, e.position().column());
  }

  /** An error in a line the weaver wrote stays the weaver's: no bad-input diagnostic for it. */
  @Test
  void anErrorInTheWeaversOwnLinesIsNotBlamedOnAnAtom() {
    AtomLibrary library = AtomLibrary.load(List.of(FOLDER)).library();
    WeaveResult r =
        new Weaver(library).weave(WeaveRequest.of(FOLDER.resolve("body-undeclared.tree")));
    List<String> lines = r.glsl().lines().toList();
    int main = lines.indexOf("void main(void) {") + 1;
    assertTrue(main > 0 && r.sourceMap().origin(main) == null);
    String output =
        "ERROR: 0:" + main + ": 'x' : undeclared identifier\nERROR: 1 compilation errors.";
    assertTrue(GlslangValidator.bodyErrors(r.glsl(), output, r.sourceMap(), "shader").isEmpty());
    assertTrue(GlslangValidator.bodyErrors(r.glsl(), output, SourceMap.EMPTY, "shader").isEmpty());
  }

  /** Bodies broken in the ways a user breaks them; none may make the weaver blame itself. */
  static final List<String> HOSTILE_BODIES =
      List.of(
          "c = vec4(1.0)",
          "c = vec4(1.0;",
          "c = vec4(1.0, ;",
          "float x = 1.0 +;\nc = vec4(x);",
          "c = vec4(1.0);\nreturn",
          "c = vec4(1.0);\nreturn c",
          "c = noSuchFunction(1.0);",
          "c = 1.0;",
          "c = vec4(1.0);\n#error the author stopped here",
          "c = vec4(1.0); }",
          "} c = vec4(1.0); {",
          "if (true) {\nc = vec4(1.0);",
          "c = vec4(1.0); /* never closed",
          "#if 1\nc = vec4(1.0);",
          "c = vec4(1.0); \\",
          "c = vec4(1.0);\n\n  ",
          "c = vec4(1.0)\n// a comment after the broken statement\n");

  /**
   * Every hostile body is refused when its atom loads (at a line of its file) or, woven in each
   * profile, accepted by glslang or rejected with every error at the atom file (A020): never an
   * error the weaver takes as its own.
   */
  @Test
  void hostileBodiesAreRefusedOrReportedAtTheAtomNeverAsTheWeavers() {
    for (String body : HOSTILE_BODIES) {
      String atom = "!!! START Hostile\n!!! @return c:VEC4_RGB\n" + body + "\n!!! END Hostile\n";
      AtomLibrary.Loaded loaded = Fixtures.withAtoms(true, atom);
      if (loaded.hasErrors()) {
        for (Diagnostic d : loaded.diagnostics()) {
          assertEquals("test1.atom", d.position().path(), d.format());
          assertTrue(d.position().line() >= 3, d.format());
          assertEquals(DiagnosticCode.Category.BAD_INPUT, d.code().category(), d.format());
        }
        continue;
      }
      for (Profile profile : List.of(Profile.GLSL110, Profile.GLSL330, Profile.VULKAN)) {
        WeaveResult r =
            new Weaver(loaded.library())
                .weave(WeaveRequest.of("h.tree", "node h = Hostile\n").withProfile(profile));
        assertTrue(r.succeeded(), () -> Fixtures.messages(r.diagnostics()));
        GlslangValidator.Result check =
            new GlslangValidator().validate(r.glsl(), profile, Stage.FRAGMENT);
        if (check.accepted()) continue;
        List<Diagnostic> errors =
            GlslangValidator.bodyErrors(r.glsl(), check.output(), r.sourceMap(), "shader");
        assertFalse(
            errors.isEmpty(),
            () ->
                profile.name() + ": the weaver blamed itself for\n" + body + "\n" + check.output());
        for (Diagnostic e : errors) {
          assertEquals("test1.atom", e.position().path(), e.format());
          assertTrue(e.position().line() >= 3 && e.position().column() >= 1, e.format());
        }
      }
    }
  }

  /** The standard library ships with the weaver: an error in its bodies is the weaver's. */
  @Test
  void anErrorInAStandardAtomsBodyStaysTheWeavers() {
    WeaveResult r =
        new Weaver(Fixtures.standard())
            .weave(WeaveRequest.of(Path.of("../examples/lambert/lambert.tree")));
    int line = -1;
    for (int n = 1; n <= r.glsl().lines().count(); n++) {
      if (r.sourceMap().origin(n) != null) {
        line = n;
        break;
      }
    }
    assertTrue(line > 0 && r.sourceMap().origin(line).position().path().startsWith("classpath:"));
    String output = "ERROR: 0:" + line + ": 'x' : undeclared identifier\n";
    assertTrue(GlslangValidator.bodyErrors(r.glsl(), output, r.sourceMap(), "shader").isEmpty());
  }

  /**
   * Every body line of every woven example, in both stages and every profile, maps to the line of
   * its atom file, with the text it was copied from (renaming aside, the woven line is that line).
   */
  @Test
  void everyBodyLineOfTheExamplesMapsToItsAtomLine() throws IOException {
    List<Path> trees;
    try (Stream<Path> walk = Files.walk(Path.of("../examples"))) {
      trees = walk.filter(p -> p.toString().endsWith(".tree")).sorted().toList();
    }
    int mapped = 0;
    for (Path tree : trees) {
      WeaveResult r =
          new Weaver(Fixtures.standard())
              .weave(WeaveRequest.of(tree).withProfile(Profile.GLSL330).withVertexStage(true));
      if (!r.succeeded()) continue;
      mapped += checkMap(r.glsl(), r.sourceMap(), r.shaderInterface().derived().keySet());
      mapped +=
          checkMap(
              r.vertex().glsl(),
              r.vertex().sourceMap(),
              r.vertex().shaderInterface().derived().keySet());
    }
    assertTrue(mapped > 500, "mapped lines: " + mapped);
  }

  private static int checkMap(String glsl, SourceMap map, java.util.Set<String> derived) {
    List<String> lines = glsl.lines().toList();
    int mapped = 0;
    for (int n = 1; n <= lines.size(); n++) {
      SourceLine origin = map.origin(n);
      if (origin == null) continue;
      mapped++;
      assertTrue(origin.position().path().contains("classpath:") || origin.position().line() > 0);
      String woven = lines.get(n - 1);
      // A part computed on the host is one name now: the line is the atom's, shorter.
      if (derived.stream().anyMatch(woven::contains)) continue;
      // Renaming changes identifiers only: the same line, token for token, where no name changed.
      assertEquals(
          origin.text().replaceAll("[A-Za-z_][A-Za-z0-9_]*", "x"),
          woven.replaceAll("[A-Za-z_][A-Za-z0-9_]*", "x"),
          "line " + n + " from " + origin.position());
    }
    return mapped;
  }
}
