package org.shadeweaver.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.EdgeCasesMode;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.LongRange;
import org.shadeweaver.Fixtures;
import org.shadeweaver.RandomTrees;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.validate.GlslangValidator;

/**
 * The {@link Invariants} as properties, over the inputs a hostile user writes: example trees with
 * line breaks, backslashes, reserved names and statements spliced in (what weaves is also accepted
 * by glslang); atoms whose ports and globals take every kind of reserved name; many threads sharing
 * one weaver.
 */
class HostileProperties {
  private static final Weaver WEAVER = new Weaver(Fixtures.standard());
  private static final GlslangValidator GLSLANG = new GlslangValidator();
  private static final String[] PIECES = {
    "\r",
    "\n",
    "\u2028",
    "\u000c",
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
    "import \"effects/lambert.tree\" as fx",
    "output ",
    "node ",
    " = Lambert",
    "feature \"f\" {",
    "x",
    "\t",
    "1-x",
    "+",
    "é"
  };
  private static final List<Path> TREES = Seeds.files(List.of(Seeds.EXAMPLES), ".tree");

  /** A tree of the examples with one to five hostile edits. */
  static String hostileTree(long seed) {
    Random r = new Random(seed);
    StringBuilder text =
        new StringBuilder(
            new String(
                Seeds.bytes(TREES.get(r.nextInt(TREES.size()))),
                java.nio.charset.StandardCharsets.UTF_8));
    int edits = 1 + r.nextInt(5);
    for (int e = 0; e < edits; e++) {
      int at = r.nextInt(text.length() + 1);
      if (r.nextInt(4) == 0 && text.length() > 0) {
        text.delete(at, Math.min(text.length(), at + r.nextInt(20)));
      } else {
        text.insert(at, PIECES[r.nextInt(PIECES.length)]);
      }
    }
    return text.toString();
  }

  @Property(tries = 300)
  void hostileTreesFailWithAPositionOrWeaveSafely(
      @ForAll @LongRange(min = 0, max = 100_000_000) long seed,
      @ForAll("profiles") Profile profile) {
    String tree = hostileTree(seed);
    WeaveRequest request =
        new WeaveRequest(
            new SourceFile("../examples/hostile.tree", tree),
            null,
            null,
            profile,
            null,
            seed % 2 == 0,
            null,
            true,
            null,
            null,
            null,
            seed % 3 == 0,
            null);
    WeaveResult r = WEAVER.weave(request);
    Invariants.diagnostics(r.diagnostics(), java.util.Set.of("../examples/hostile.tree"));
    Invariants.outcome(r);
    Invariants.noTextBecameCode(r);
    Invariants.sameText(r, WEAVER.weave(request));
    if (r.succeeded()) {
      GlslangValidator.Result check = GLSLANG.validate(r.glsl(), profile);
      assertTrue(check.accepted(), () -> tree + "\n" + check.output() + "\n" + r.glsl());
    }
  }

  /** Names for ports and globals: each kind of reserved name, and plain ones. */
  private static final String[] NAMES = {
    "if",
    "float",
    "vec3",
    "sampler",
    "input",
    "mix",
    "max",
    "tan",
    "texture2D",
    "gl_x",
    "gl_FragColor",
    "a__b",
    "__x",
    "FLOAT",
    "VEC3_RGB",
    "TEX2D",
    "fragColor",
    "main",
    "FragmentUniforms",
    "VertexUniforms",
    "color",
    "gain",
    "x",
    "x_2",
    "nor"
  };

  /**
   * An atom whose two params, return and uniform take names from {@link #NAMES}, with a body that
   * is legal GLSL whatever they are renamed to: either loading reports the names (A016), or the
   * woven shader is accepted by glslang in every profile.
   */
  @Property(tries = 120, edgeCases = EdgeCasesMode.NONE)
  void reservedNamesAreRefusedAtLoadOrWovenLegally(
      @ForAll @IntRange(min = 0, max = 24) int a,
      @ForAll @IntRange(min = 0, max = 24) int b,
      @ForAll @IntRange(min = 0, max = 24) int c,
      @ForAll @IntRange(min = 0, max = 24) int g) {
    String pa = NAMES[a];
    String pb = NAMES[b];
    String ret = NAMES[c];
    String uni = NAMES[g];
    if (pa.equals(pb) || pa.equals(ret) || pb.equals(ret)) return;
    String atom =
        "!!! START Named\n!!! @param "
            + pa
            + ":VEC4_RGB\n!!! @param "
            + pb
            + ":FLOAT = "
            + uni
            + "\n!!! @uniform "
            + uni
            + ":FLOAT\n!!! @return "
            + ret
            + ":VEC4_RGB\n"
            + ret
            + " = "
            + pa
            + " * "
            + pb
            + ";\n!!! END Named\n";
    AtomLibrary.Loaded loaded = Fixtures.withAtoms(true, atom);
    if (loaded.hasErrors()) {
      assertTrue(
          loaded.diagnostics().stream()
              .filter(d -> d.isError())
              .allMatch(
                  d ->
                      d.code() == DiagnosticCode.ATOM_RESERVED_NAME
                          || d.code() == DiagnosticCode.ATOM_GLOBAL_CONFLICT
                          || d.code() == DiagnosticCode.ATOM_DUPLICATE_PORT),
          () -> Fixtures.messages(loaded.diagnostics()));
      return;
    }
    for (Profile p : Profile.all()) {
      WeaveResult r =
          new Weaver(loaded.library())
              .weave(
                  WeaveRequest.of(
                          "named.tree",
                          "node e = CubeMap\nnode n = Named\nnode m = Named\ne -> n -> m\n")
                      .withProfile(p)
                      .withVertexStage(true));
      assertTrue(r.succeeded(), () -> atom + Fixtures.messages(r.diagnostics()));
      GlslangValidator.Result check = GLSLANG.validate(r.glsl(), p);
      assertTrue(check.accepted(), () -> atom + check.output() + "\n" + r.glsl());
    }
  }

  /** Eight threads sharing one weaver write exactly what one thread writes. */
  @Property(tries = 6)
  void eightThreadsSharingOneWeaverWriteByteIdenticalShaders(
      @ForAll @LongRange(min = 0, max = 1_000_000) long seed) throws Exception {
    List<WeaveRequest> requests = new ArrayList<>();
    for (int i = 0; i < 24; i++) {
      String tree =
          i % 3 == 0
              ? hostileTree(seed + i)
              : RandomTrees.generate(Fixtures.standard(), seed + i, 5 + i, 6);
      requests.add(
          WeaveRequest.of("t" + i + ".tree", tree)
              .withProfile(Profile.all().get(i % 3))
              .withVertexStage(i % 2 == 0));
    }
    Weaver shared = new Weaver(Fixtures.standard());
    List<String> alone = new ArrayList<>();
    for (WeaveRequest q : requests) alone.add(text(new Weaver(Fixtures.standard()).weave(q)));
    ExecutorService pool = Executors.newFixedThreadPool(8);
    try {
      List<Future<String>> futures = new ArrayList<>();
      for (int round = 0; round < 4; round++) {
        for (WeaveRequest q : requests) futures.add(pool.submit(() -> text(shared.weave(q))));
      }
      for (int k = 0; k < futures.size(); k++)
        assertEquals(alone.get(k % requests.size()), futures.get(k).get());
    } finally {
      pool.shutdownNow();
    }
  }

  private static String text(WeaveResult r) {
    StringBuilder out = new StringBuilder(String.valueOf(r.glsl()));
    if (r.vertex() != null) out.append(r.vertex().glsl());
    r.diagnostics().forEach(d -> out.append(d.format()).append('\n'));
    return out.toString();
  }

  @Provide
  Arbitrary<Profile> profiles() {
    return Arbitraries.of(Profile.all());
  }
}
