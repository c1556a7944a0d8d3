package org.shadeweaver.fuzz;

import static org.junit.jupiter.api.Assertions.assertTrue;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Set;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Named;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.shadeweaver.Fixtures;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.search.SearchOrder;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.tree.ImportPolicy;
import org.shadeweaver.validate.GlslangValidator;

/**
 * Fuzzes the whole weave: the standard library, plus one fuzzed atom file when the options byte
 * says so, a fuzzed tree, and a fuzzed choice of profile, coercion order, variants and vertex
 * stage. An input is an options byte, then the tree, or, with bit 7 of the options, the atom file,
 * a NUL and the tree (see {@link Seeds#weaveInput}). Without an atom file the standard library is
 * loaded once, which keeps the fuzzer fast where most of the weaver is. Every result must satisfy
 * {@link Invariants}, weaving it again must give the same text, and with the standard library alone
 * what weaves must be legal GLSL.
 */
class WeaveFuzzTest {
  private static final AtomicInteger RUNS = new AtomicInteger();
  private static final String TREE = "../examples/fuzz.tree";
  private static final ImportPolicy POLICY =
      ImportPolicy.confined(List.of(Path.of("../examples")), List.of());
  private static final String SIMPLE_TREE = "node e = CubeMap\nnode m = Modulate\ne -> m\n";
  private static final int WITH_ATOMS = 128;
  private static final Weaver STANDARD = new Weaver(Fixtures.standard());
  private static final GlslangValidator GLSLANG = new GlslangValidator();

  static Stream<Arguments> seeds() {
    List<Arguments> out = new ArrayList<>();
    List<Path> trees = Seeds.trees();
    for (int i = 0; i < trees.size(); i++) {
      out.add(
          Arguments.of(
              Named.of(
                  trees.get(i).toString(),
                  Seeds.weaveInput(i % WITH_ATOMS, null, Seeds.bytes(trees.get(i))))));
    }
    List<Path> atoms =
        Seeds.files(List.of(Seeds.BAD_INPUT, Seeds.BAD_ATOMS, Seeds.CLI_TESTS), ".atom");
    for (int i = 0; i < atoms.size(); i++) {
      out.add(
          Arguments.of(
              Named.of(
                  atoms.get(i).toString(),
                  Seeds.weaveInput(
                      WITH_ATOMS | (i % WITH_ATOMS),
                      Seeds.bytes(atoms.get(i)),
                      Seeds.utf8(SIMPLE_TREE)))));
    }
    return out.stream();
  }

  @MethodSource("seeds")
  @FuzzTest(maxDuration = "10m")
  void weave(byte[] input) {
    RUNS.incrementAndGet();
    if (input.length == 0) return;
    int options = input[0] & 0xFF;
    int nul = 1;
    if ((options & WITH_ATOMS) != 0) while (nul < input.length && input[nul] != 0) nul++;
    byte[] atomBytes = Arrays.copyOfRange(input, 1, nul);
    int treeStart = (options & WITH_ATOMS) != 0 ? Math.min(nul + 1, input.length) : 1;
    byte[] treeBytes = Arrays.copyOfRange(input, treeStart, input.length);

    Diagnostics read = new Diagnostics();
    List<SourceFile> atomFiles = new ArrayList<>();
    if (atomBytes.length > 0) {
      SourceFile f = SourceFile.fromBytes("fuzz.atom", atomBytes, read);
      if (f != null) atomFiles.add(f);
    }
    SourceFile tree = SourceFile.fromBytes(TREE, treeBytes, read);
    Invariants.diagnostics(read.list(), Set.of("fuzz.atom", TREE));
    if (tree == null || read.hasErrors()) return;
    Weaver weaver = STANDARD;
    if ((options & WITH_ATOMS) != 0) {
      AtomLibrary.Loaded loaded = AtomLibrary.fromSources(List.of(), atomFiles, true);
      Invariants.diagnostics(loaded.diagnostics(), Set.of("fuzz.atom"));
      if (loaded.hasErrors()) return;
      weaver = new Weaver(loaded.library());
    }
    WeaveRequest request = request(tree, options);
    WeaveResult r = weaver.weave(request);
    Invariants.diagnostics(r.diagnostics(), Set.of("fuzz.atom", TREE));
    Invariants.outcome(r);
    Invariants.noTextBecameCode(r);
    Invariants.sameText(r, weaver.weave(request));
    if (weaver == STANDARD && r.succeeded() && (r.glsl().hashCode() & 15) == 0)
      validate(r, request.profile());
  }

  /**
   * A tree over the standard library either fails with a positioned error or weaves legal GLSL:
   * glslang checks one successful weave in sixteen (chosen by its text, so a run repeats).
   */
  private static void validate(WeaveResult r, Profile profile) {
    GlslangValidator.Result check = GLSLANG.validate(r.glsl(), profile);
    assertTrue(check.accepted(), () -> check.output() + "\n" + r.glsl());
    if (r.vertex() != null) {
      GlslangValidator.Result vertex = GLSLANG.validate(r.vertex().glsl(), profile, Stage.VERTEX);
      assertTrue(vertex.accepted(), () -> vertex.output() + "\n" + r.vertex().glsl());
    }
  }

  /**
   * The options byte: profile (bits 0-1; 3 is profile 0 with --strict), vertex stage, cheapest
   * order, two variants, no renormalization.
   */
  static WeaveRequest request(SourceFile tree, int options) {
    List<String> variants = new ArrayList<>();
    if ((options & 16) != 0) variants.add("unguarded");
    if ((options & 32) != 0) variants.add("per-vertex");
    return new WeaveRequest(
        tree,
        null,
        null,
        Profile.all().get((options & 3) % 3),
        (options & 8) != 0 ? SearchOrder.CHEAPEST : SearchOrder.PAPER,
        (options & 4) != 0,
        variants,
        (options & 64) == 0,
        POLICY,
        null,
        null,
        (options & 3) == 3,
        null);
  }

  @AfterAll
  static void everySeedRan() {
    assertTrue(RUNS.get() > 60, "ran " + RUNS.get() + " seeds");
  }
}
