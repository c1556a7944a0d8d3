package org.shadeweaver.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.LongRange;

/**
 * Whatever tree a user hands the command: it exits 0 or 1 (never 3, the weaver's own fault), prints
 * nothing on stdout unless it exits 0, prints no stack trace, and never writes the tree.
 */
class CliProperties {
  private static final String[] PIECES = {
    "\r",
    "\n",
    "\u2028",
    "\\",
    "\"",
    "#define max min",
    "gl_",
    "__",
    "->",
    ".",
    "{",
    "}",
    "=",
    "merge a b",
    "import \"../effects/lambert.tree\" as fx",
    "output ",
    "node ",
    " = Lambert",
    "feature \"f\" {",
    "x",
    "\t",
    "+"
  };
  private static final String BASE =
      """
      shader "Lambert"
      node light   = LightVector
      node diffuse = Lambert
      light -> diffuse
      feature "Lambertian diffuse" { light diffuse }
      """;

  static String hostile(long seed) {
    Random r = new Random(seed);
    StringBuilder text = new StringBuilder(BASE);
    for (int e = 0, n = 1 + r.nextInt(5); e < n; e++) {
      int at = r.nextInt(text.length() + 1);
      if (r.nextInt(4) == 0) {
        text.delete(at, Math.min(text.length(), at + r.nextInt(20)));
      } else {
        text.insert(at, PIECES[r.nextInt(PIECES.length)]);
      }
    }
    return text.toString();
  }

  @Property(tries = 150)
  void theCommandNeverBlamesItselfNorWritesOnFailureNorTouchesTheTree(
      @ForAll @LongRange(min = 0, max = 100_000_000) long seed) throws IOException {
    Path dir = Files.createTempDirectory("weaver-cli-property");
    Path tree = dir.resolve("hostile.tree");
    Files.writeString(tree, hostile(seed), StandardCharsets.UTF_8);
    byte[] before = Files.readAllBytes(tree);
    Path frag = dir.resolve("out.frag");
    for (List<String> args :
        List.of(
            List.of("weave", tree.toString()),
            List.of("check", tree.toString()),
            List.of(
                "weave",
                tree.toString(),
                "--profile",
                "vulkan",
                "-o",
                frag.toString(),
                "--vertex",
                dir.resolve("out.vert").toString(),
                "--interface",
                dir.resolve("out.json").toString()))) {
      Transcript t = new Transcript(args, Map.of(), -1, "", "").run();
      assertTrue(t.exit() == Main.OK || t.exit() == Main.BAD_INPUT, () -> t.format());
      if (t.exit() != Main.OK) {
        assertEquals("", t.stdout(), t::format);
        assertFalse(Files.exists(frag), "nothing written on failure");
      }
      assertFalse(
          t.stderr().contains("Exception") || t.stderr().contains("    at org."), t::format);
      assertArrayEquals(before, Files.readAllBytes(tree));
    }
    Transcript onto =
        new Transcript(
                List.of("weave", tree.toString(), "-o", tree.toString()), Map.of(), -1, "", "")
            .run();
    assertEquals(Main.USAGE, onto.exit(), onto::format);
    assertArrayEquals(before, Files.readAllBytes(tree));
  }
}
