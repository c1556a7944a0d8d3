package org.shadeweaver.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.Severity;

/**
 * What a hostile user did to the command line: outputs over inputs, unwritable outputs after the
 * shader was printed, unknown variants, floods of diagnostics. Inputs are never written, stdout
 * stays empty on failure, and the exit code comes from the diagnostics' categories.
 */
class CliSafetyTest {
  @TempDir Path dir;

  private static final String LAMBERT =
      """
      node light   = LightVector
      node diffuse = Lambert
      light -> diffuse
      """;

  private Transcript run(String... args) {
    return new Transcript(List.of(args), Map.of(), -1, "", "").run();
  }

  private Path write(String name, String text) throws IOException {
    Path file = dir.resolve(name);
    Files.createDirectories(file.getParent());
    Files.writeString(file, text);
    return file;
  }

  @Test
  void weavingATreeOntoItselfIsRefusedAndTheTreeKept() throws IOException {
    Path tree = write("in.tree", LAMBERT);
    byte[] before = Files.readAllBytes(tree);
    Transcript t = run("weave", tree.toString(), "-o", tree.toString());
    assertEquals(Main.USAGE, t.exit(), t.stderr());
    assertArrayEquals(before, Files.readAllBytes(tree));
    assertEquals("", t.stdout());
    assertTrue(t.stderr().contains("error[U001]"), t.stderr());
    // The same file under another name.
    Files.createLink(dir.resolve("alias.frag"), tree);
    t = run("weave", tree.toString(), "--vertex", dir.resolve("alias.frag").toString());
    assertEquals(Main.USAGE, t.exit(), t.stderr());
    assertArrayEquals(before, Files.readAllBytes(tree));
  }

  @Test
  void noOutputOverwritesAnImportedTreeOrAnAtomFile() throws IOException {
    Path effect = write("fx/light.tree", LAMBERT);
    Path tree = write("main.tree", "import \"fx/light.tree\" as l\n");
    Path atom =
        write(
            "atoms/Tint.atom",
            "!!! START Tint\n!!! @param c:VEC4_RGB\n!!! @return d:VEC4_RGB\n"
                + "d = c;\n!!! END Tint\n");
    byte[] effectBefore = Files.readAllBytes(effect);
    byte[] atomBefore = Files.readAllBytes(atom);
    Transcript t = run("weave", tree.toString(), "-o", effect.toString());
    assertEquals(Main.USAGE, t.exit(), t.stderr());
    t =
        run(
            "weave",
            tree.toString(),
            "--atoms",
            dir.resolve("atoms").toString(),
            "--interface",
            atom.toString());
    assertEquals(Main.USAGE, t.exit(), t.stderr());
    assertArrayEquals(effectBefore, Files.readAllBytes(effect));
    assertArrayEquals(atomBefore, Files.readAllBytes(atom));
  }

  @Test
  void anUnwritableOutputFailsBeforeAnythingIsPrintedOrWritten() throws IOException {
    Path tree = write("in.tree", LAMBERT);
    Path frag = dir.resolve("out.frag");
    for (String option : List.of("--interface", "--vertex")) {
      Transcript t =
          run(
              "weave",
              tree.toString(),
              "-o",
              frag.toString(),
              option,
              dir.resolve("missing/folder/x").toString());
      assertEquals(Main.USAGE, t.exit(), t.stderr());
      assertFalse(Files.exists(frag), "nothing written when one output cannot be");
      t = run("weave", tree.toString(), option, dir.resolve("missing/folder/x").toString());
      assertEquals(Main.USAGE, t.exit(), t.stderr());
      assertEquals("", t.stdout(), "no shader printed before the failure");
    }
  }

  @Test
  void devicesAreWrittenToAndLinksWrittenThrough() throws IOException {
    Path tree = write("in.tree", LAMBERT);
    // Moving a temporary file onto /dev/null (as root) used to replace the device with a file.
    Transcript t = run("weave", tree.toString(), "-o", "/dev/null", "--interface", "/dev/null");
    assertEquals(0, t.exit(), t.stderr());
    assertFalse(Files.isRegularFile(Path.of("/dev/null")), "/dev/null is still a device");
    Path real = write("out/real.frag", "old");
    Path link = Files.createSymbolicLink(dir.resolve("link.frag"), real);
    t = run("weave", tree.toString(), "-o", link.toString());
    assertEquals(0, t.exit(), t.stderr());
    assertTrue(Files.isSymbolicLink(link), "the link is kept");
    assertTrue(Files.readString(real).startsWith("#version"), "the file it names is written");
  }

  @Test
  void anUnknownVariantIsBadUsage() throws IOException {
    Transcript t = run("weave", write("in.tree", LAMBERT).toString(), "--variant", "unguarde");
    assertEquals(Main.USAGE, t.exit(), t.stderr());
    assertEquals("", t.stdout());
    assertTrue(t.stderr().contains("unguarded"), t.stderr());
  }

  @Test
  void theWeaversOwnVariantsAreNoUserChoice() throws IOException {
    // The unitary form of a normal's basis change is right only for a declared unitary transform
    // (--unitary), and the vertex-stage forms only in the vertex stage: the weaver picks them.
    for (String own : new String[] {"unitary", "vertex-stage"}) {
      Transcript t = run("weave", write("in.tree", LAMBERT).toString(), "--variant", own);
      assertEquals(Main.USAGE, t.exit(), t.stderr());
      assertTrue(t.stderr().contains("error[U"), t.stderr());
      assertTrue(
          !t.stderr().contains(", " + own) && !t.stderr().contains("have " + own), t.stderr());
    }
  }

  @Test
  void oneMalformedLineCannotFloodStderr() throws IOException {
    StringBuilder members = new StringBuilder();
    for (int i = 0; members.length() < 9_000; i++) members.append("ghost").append(i).append(' ');
    Path tree = write("flood.tree", "node e = CubeMap\nfeature \"f\" { " + members + "}\n");
    Transcript t = run("weave", tree.toString());
    assertEquals(Main.BAD_INPUT, t.exit());
    assertTrue(t.stderr().length() < 100_000, "stderr is " + t.stderr().length() + " characters");
    assertTrue(t.stderr().contains("more diagnostics not shown"), t.stderr());
  }

  @Test
  void includeFoldersAreSearchedForImports() throws IOException {
    write("lib/light.tree", LAMBERT);
    Path tree = write("trees/main.tree", "import \"light.tree\" as l\n");
    assertEquals(Main.BAD_INPUT, run("check", tree.toString()).exit());
    Transcript t = run("check", tree.toString(), "--include", dir.resolve("lib").toString());
    assertEquals(Main.OK, t.exit(), t.stderr());
    t = run("weave", tree.toString(), "--include", dir.resolve("lib").toString());
    assertEquals(Main.OK, t.exit(), t.stderr());
    assertTrue(t.stdout().startsWith("#version 110"));
    t = run("explain", tree.toString(), "--include", dir.resolve("lib").toString());
    assertEquals(Main.OK, t.exit(), t.stderr());
  }

  @Test
  void everyCommandThatWeavesTakesEveryWeaveOption() {
    List<String> weaveOptions =
        List.of(
            "--atoms",
            "--include",
            "--variant",
            "--coercion-order",
            "--skip-renormalization",
            "--unitary",
            "--cost-order",
            "--strict");
    for (String command :
        List.of("weave", "check", "explain", "render", "golden", "preview", "diagram")) {
      Transcript t = run(command, "--help");
      assertEquals(Main.OK, t.exit(), command + ": " + t.stderr());
      for (String option : weaveOptions) {
        assertTrue(t.stdout().contains(option), command + " has no " + option + ":\n" + t.stdout());
      }
    }
  }

  @Test
  void theExitCodeIsTheWorstCategoryAmongTheErrors() {
    Position at = Position.synthetic("t");
    Diagnostic input = new Diagnostic(Severity.ERROR, DiagnosticCode.TREE_SYNTAX, at, "x", "");
    Diagnostic usage =
        new Diagnostic(Severity.ERROR, DiagnosticCode.USAGE_CANNOT_WRITE, at, "x", "");
    Diagnostic tool =
        new Diagnostic(Severity.ERROR, DiagnosticCode.VALIDATION_TOOL_MISSING, at, "x", "");
    Diagnostic bug =
        new Diagnostic(Severity.ERROR, DiagnosticCode.VALIDATION_REJECTED, at, "x", "");
    Diagnostic warning =
        new Diagnostic(Severity.WARNING, DiagnosticCode.VALIDATION_REJECTED, at, "x", "");
    assertEquals(Main.OK, Report.exitCode(List.of(warning)));
    assertEquals(Main.BAD_INPUT, Report.exitCode(List.of(input, warning)));
    assertEquals(Main.USAGE, Report.exitCode(List.of(input, usage)));
    assertEquals(Main.TOOL_MISSING, Report.exitCode(List.of(usage, tool, input)));
    assertEquals(Main.INTERNAL, Report.exitCode(List.of(tool, bug)));
  }
}
