package org.shadeweaver;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.LongRange;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.SourceFile;

/**
 * Mangled trees and atom files (lines dropped, doubled, swapped, cut, characters spliced in) never
 * make the weaver throw: it either weaves or reports positioned errors, and never both.
 */
class MalformedInputProperties {
  private static final String[] PIECES = {
    "->", ".", "\"", "{", "}", "=", "!!!", "@param", "START", "END", ":", "_", "$s", "VEC3", "node",
    "merge", "import", "#", "\t", " ", "\n", "x", "TEX2D"
  };

  static String mangle(String text, long seed) {
    Random r = new Random(seed);
    List<String> lines = new ArrayList<>(List.of(text.split("\n", -1)));
    int edits = 1 + r.nextInt(4);
    for (int e = 0; e < edits && !lines.isEmpty(); e++) {
      int i = r.nextInt(lines.size());
      switch (r.nextInt(6)) {
        case 0 -> lines.remove(i);
        case 1 -> lines.add(i, lines.get(i));
        case 2 -> lines.set(i, lines.get(i).substring(0, r.nextInt(lines.get(i).length() + 1)));
        case 3 -> {
          int j = r.nextInt(lines.size());
          String t = lines.get(i);
          lines.set(i, lines.get(j));
          lines.set(j, t);
        }
        default -> {
          String l = lines.get(i);
          int at = r.nextInt(l.length() + 1);
          lines.set(i, l.substring(0, at) + PIECES[r.nextInt(PIECES.length)] + l.substring(at));
        }
      }
    }
    return String.join("\n", lines);
  }

  @Property(tries = 400)
  void mangledTreesNeverThrow(@ForAll @LongRange(min = 0, max = 10_000_000) long seed) {
    String tree =
        mangle(WeaverTest.BUMPY_GLASS + "output sum\nfresnel.fresnelRatio -> invert.x\n", seed);
    for (Profile p : List.of(Profile.GLSL110, Profile.VULKAN)) {
      WeaveResult r =
          new Weaver(Fixtures.standard())
              .weave(WeaveRequest.of("m.tree", tree).withProfile(p).withVertexStage(true));
      assertTrue(
          r.succeeded() == (r.glsl() != null) && r.succeeded() != !r.errors().isEmpty(),
          () -> tree + Fixtures.messages(r.diagnostics()));
    }
  }

  /** Once threw: a mangled body identifier that looked like a type made the writer's parse fail. */
  @net.jqwik.api.Example
  void regressionSeed875773() {
    mangledAtomFilesNeverThrow(875773);
  }

  @Property(tries = 300)
  void mangledAtomFilesNeverThrow(@ForAll @LongRange(min = 0, max = 10_000_000) long seed) {
    String atoms =
        mangle(
            """
        !!! STARTROUTINE helper
        float helper(float x) { return x; }
        !!! ENDROUTINE helper
        !!! START Shade
        !!! @doc A test atom.
        !!! @uniform gain:FLOAT
        !!! @varying vLight_w:VEC3_W_VEC
        !!! @routine helper
        !!! @param n:VEC3_U_$s_NOR = nor
        !!! @varying nor:VEC3_O_NOR
        !!! @param l:VEC3_U_$s_VEC = vLight_w
        !!! @return c:VEC4_RGB
        c = vec4(helper(gain) * max(dot(n, l), 0.0));
        !!! END Shade
        !!! START Widen
        !!! @coercion cost=2
        !!! @resets length
        !!! @param a:VEC3_W_VEC
        !!! @return b:VEC3_E_VEC
        b = a;
        !!! END Widen
        """,
            seed);
    AtomLibrary.Loaded loaded =
        AtomLibrary.fromSources(List.of(), List.of(new SourceFile("m.atom", atoms)), true);
    if (loaded.hasErrors()) {
      for (Diagnostic d : loaded.diagnostics()) assertTrue(d.position().line() >= 0);
      return;
    }
    WeaveResult r =
        new Weaver(loaded.library())
            .weave(
                WeaveRequest.of("t.tree", "node s = Shade\nnode n = NormalMap\nn -> s\n")
                    .withVertexStage(true));
    assertTrue(
        r.succeeded() == (r.glsl() != null), () -> atoms + Fixtures.messages(r.diagnostics()));
  }
}
