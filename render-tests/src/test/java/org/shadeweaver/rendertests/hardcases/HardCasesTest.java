package org.shadeweaver.rendertests.hardcases;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.lang.reflect.Method;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.ConcurrentHashMap;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.shadeweaver.Weaver;
import org.shadeweaver.render.RenderJob;
import org.shadeweaver.render.RenderedImage;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.Diagnostics;

/**
 * The numerical hard cases of issue 5, rendered on lavapipe under the Khronos validation layer.
 * Groups 1-9 are full-screen sweeps ({@link Cases}): the library's atom bodies (guarded) and the
 * naive formulas (unguarded) at the same float inputs, compared per pixel with a double-precision
 * evaluation of the library's formula. Group 7 adds the mesh tangent generator on degenerate meshes
 * and bump-mapped renders down a sphere's pole; group 10 renders the Blinn-Phong scene at scales
 * 1e-4 and 1e4 against scale 1. The guarded code must have no NaN or Inf pixel and stay within each
 * case's tolerance; the unguarded numbers are reported, not asserted.
 *
 * <p>Writes {@code render-tests/target/hardcases/report.md}. With {@code -Dweaver.update=true} it
 * also copies it to {@code docs/HARD-CASES.md}; otherwise it checks that the checked-in copy lists
 * the same cases (the numbers may differ in the last digits on another CPU, so they are not
 * compared).
 */
class HardCasesTest {
  static final Path WORK = Path.of("render-tests/target/hardcases");
  static final Path DOC = Path.of("docs/HARD-CASES.md");
  static final Weaver WEAVER = new Weaver(Sweep.LIBRARY);
  static final RenderJob.Options OPTIONS =
      new RenderJob.Options(RenderJob.defaultHarness(), 64, 64, 1, true);

  /** One report row, keyed by group and order. */
  record Row(
      int group,
      String name,
      String pixels,
      String guarded,
      String unguarded,
      String cost,
      String note) {}

  static final Map<String, Row> ROWS = new ConcurrentHashMap<>();

  @TestFactory
  Stream<DynamicTest> sweeps() {
    List<SweepCase> cases = Cases.all();
    List<DynamicTest> tests = new ArrayList<>();
    for (int k = 0; k < cases.size(); k++) {
      SweepCase c = cases.get(k);
      String key = String.format(Locale.ROOT, "%02d-%02d", c.group(), k);
      tests.add(DynamicTest.dynamicTest(c.id(), () -> runSweep(key, c)));
    }
    return tests.stream();
  }

  private static void runSweep(String key, SweepCase c) throws IOException {
    Path work = WORK.resolve(c.id());
    Sweep.Rendered r = Sweep.render(c, work);
    RenderedImage img = r.image();
    Stats guarded = new Stats();
    Stats unguarded = new Stats();
    int w = c.width();
    for (int y = 0; y < c.height(); y++) {
      for (int x = 0; x < w; x++) {
        int i = y * w + x;
        double[] ref = c.reference().of(r.inputs()[i]);
        double[] alt = c.alternative() == null ? null : c.alternative().of(r.inputs()[i]);
        guarded.add(i, img.pixel(x, y), ref, alt, c.channels());
        unguarded.add(i, img.pixel(x + w, y), ref, alt, c.channels());
      }
    }
    int[] cost = Sweep.cost(c, work);
    String costText =
        cost == null
            ? "spirv-opt missing"
            : String.format(Locale.ROOT, "%+d (%d vs %d)", cost[0] - cost[1], cost[0], cost[1]);
    ROWS.put(
        key,
        new Row(
            c.group(),
            c.name(),
            w + "x" + c.height(),
            cell(guarded),
            cell(unguarded),
            costText,
            c.note()));
    String where =
        guarded.worstNonFinite >= 0
            ? describe(c, r, guarded.worstNonFinite)
            : guarded.worst >= 0 ? describe(c, r, guarded.worst) : "";
    assertEquals(
        0,
        guarded.nonFinite,
        c.id() + ": the library's code gave non-finite pixels, first " + where);
    assertTrue(
        guarded.maxScaled <= c.tolerance(),
        c.id()
            + ": the library's error "
            + guarded.maxScaled
            + " exceeds "
            + c.tolerance()
            + " at "
            + where);
  }

  private static String describe(SweepCase c, Sweep.Rendered r, int i) {
    int x = i % c.width();
    int y = i / c.width();
    float[] in = r.inputs()[i];
    return "pixel ("
        + x
        + ", "
        + y
        + "): inputs "
        + Arrays.toString(in)
        + ", got "
        + Arrays.toString(r.image().pixel(x, y))
        + ", expected "
        + Arrays.toString(c.reference().of(in));
  }

  private static String cell(Stats s) {
    return Stats.num(s.maxAbs) + " | " + s.ulp() + " | " + s.nonFinite;
  }

  // ------------------------------------------------------------------ group 7: the mesh tangents

  /** The package-private tangent generator of the render package, through reflection. */
  static double[] tangents(double[] positions, double[] normals, double[] uvs, int[] indices)
      throws ReflectiveOperationException {
    Class<?> k = Class.forName("org.shadeweaver.render.TangentFrames");
    Method m =
        k.getDeclaredMethod("compute", double[].class, double[].class, double[].class, int[].class);
    m.setAccessible(true);
    return (double[]) m.invoke(null, positions, normals, uvs, indices);
  }

  record Mesh(
      String name,
      double[] positions,
      double[] normals,
      double[] uvs,
      int[] indices,
      double expectedW) {}

  static List<Mesh> degenerateMeshes() {
    double[] quad = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    double[] up = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    int[] two = {0, 1, 2, 0, 2, 3};
    double[] uv = {0, 0, 1, 0, 1, 1, 0, 1};
    List<Mesh> m = new ArrayList<>();
    m.add(new Mesh("regular quad", quad, up, uv, two, 1));
    m.add(
        new Mesh(
            "mirrored UVs (u flipped)", quad, up, new double[] {1, 0, 0, 0, 0, 1, 1, 1}, two, -1));
    m.add(
        new Mesh(
            "zero-area UVs (all equal)",
            quad,
            up,
            new double[] {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5},
            two,
            1));
    m.add(
        new Mesh(
            "zero-area UVs (collinear)",
            quad,
            up,
            new double[] {0, 0, 0.5, 0.5, 1, 1, 0.25, 0.25},
            two,
            1));
    m.add(
        new Mesh(
            "UV area 1e-20",
            quad,
            up,
            new double[] {0, 0, 1e-10, 0, 1e-10, 1e-10, 0, 1e-10},
            two,
            1));
    // dP/du along +X, and the vertex normals lie along +X too: the tangent is parallel to the
    // normal.
    m.add(
        new Mesh(
            "tangent parallel to the normal",
            quad,
            new double[] {1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0},
            uv,
            two,
            Double.NaN));
    m.add(
        new Mesh(
            "zero tangent (collapsed positions)",
            new double[] {0.3, 0.3, 0, 0.3, 0.3, 0, 0.3, 0.3, 0, 0.3, 0.3, 0},
            up,
            uv,
            two,
            1));
    m.add(new Mesh("zero normal", quad, new double[12], uv, two, Double.NaN));
    m.add(new Mesh("huge positions (1e30)", scaled(quad, 1e30), up, uv, two, 1));
    m.add(new Mesh("tiny positions (1e-30)", scaled(quad, 1e-30), up, uv, two, 1));
    return m;
  }

  private static double[] scaled(double[] a, double s) {
    double[] o = a.clone();
    for (int i = 0; i < o.length; i++) o[i] *= s;
    return o;
  }

  @Test
  void tangentFramesOfDegenerateMeshesAreFiniteUnitAndOrthogonal() throws Exception {
    StringBuilder failures = new StringBuilder();
    int k = 0;
    for (Mesh m : degenerateMeshes()) {
      double[] t = tangents(m.positions(), m.normals(), m.uvs(), m.indices());
      int n = m.positions().length / 3;
      int nonFinite = 0;
      double lengthError = 0;
      double orthogonality = 0;
      boolean handedness = true;
      for (int i = 0; i < n; i++) {
        double[] tv = {t[i * 4], t[i * 4 + 1], t[i * 4 + 2]};
        double[] nv = {m.normals()[i * 3], m.normals()[i * 3 + 1], m.normals()[i * 3 + 2]};
        double w = t[i * 4 + 3];
        if (!(Double.isFinite(tv[0])
            && Double.isFinite(tv[1])
            && Double.isFinite(tv[2])
            && Double.isFinite(w))) {
          nonFinite++;
          continue;
        }
        lengthError = Math.max(lengthError, Math.abs(D.length(tv) - 1));
        double nl = D.length(nv);
        if (nl > 0) orthogonality = Math.max(orthogonality, Math.abs(D.dot(tv, nv)) / nl);
        if (Math.abs(w) != 1 || (!Double.isNaN(m.expectedW()) && w != m.expectedW()))
          handedness = false;
      }
      ROWS.put(
          String.format(Locale.ROOT, "07-t%02d", k++),
          new Row(
              7,
              "TangentFrames: " + m.name(),
              n + " vertices",
              Stats.num(lengthError) + " | - | " + nonFinite,
              "-",
              "-",
              "max ||T| - 1| and non-finite count; max |T.N| = "
                  + Stats.num(orthogonality)
                  + (handedness
                      ? "; w = " + (Double.isNaN(m.expectedW()) ? "+-1" : (int) m.expectedW())
                      : "; w WRONG")));
      if (nonFinite > 0 || lengthError > 1e-12 || orthogonality > 1e-12 || !handedness) {
        failures
            .append('\n')
            .append(m.name())
            .append(": non-finite ")
            .append(nonFinite)
            .append(", ||T|-1| ")
            .append(lengthError)
            .append(", |T.N| ")
            .append(orthogonality)
            .append(", handedness ")
            .append(handedness ? "ok" : "wrong")
            .append(' ')
            .append(Arrays.toString(t));
      }
    }
    assertTrue(failures.length() == 0, "tangent frames:" + failures);
  }

  // ------------------------------------------------------------------ groups 7 and 10: scenes

  record SceneCase(
      int group,
      String name,
      Path tree,
      Path scene,
      Path baseline,
      Path naive,
      double tolerance,
      String note) {}

  static final Path RESOURCES = Path.of("render-tests/src/test/resources/hardcases");

  static List<SceneCase> sceneCases() {
    Path blinn = Path.of("examples/blinn-phong/blinn-phong.tree");
    Path bump = Path.of("examples/bump-mapping/bump-mapping.tree");
    Path naiveBlinn = RESOURCES.resolve("naive-blinn-phong.frag");
    Path naiveBump = RESOURCES.resolve("naive-bump-mapping.frag");
    return List.of(
        new SceneCase(
            10,
            "Blinn-Phong scene at scale 1e-4",
            blinn,
            RESOURCES.resolve("scale-1e-4.scene"),
            RESOURCES.resolve("scale-1.scene"),
            naiveBlinn,
            2e-3,
            "examples/blinn-phong/blinn-phong.tree, 64x64, every length times 1e-4; error against "
                + "the woven render at scale 1 (unguarded: naive-blinn-phong.frag). Normalization: "
                + "the woven shader's, zero-safe for the interpolated normal (VEC3_BND_O_NOR) and the "
                + "light vector (VEC3_BND_W_VEC), plain normalize for the view vector "
                + "(VEC3_NZ_BND_W_VEC): at 1e-4 the light vector is 1e-4 long, its squared length "
                + "1e-8, far from underflow, so the zero-safe guard is exact here"),
        new SceneCase(
            10,
            "Blinn-Phong scene at scale 1e4",
            blinn,
            RESOURCES.resolve("scale-1e4.scene"),
            RESOURCES.resolve("scale-1.scene"),
            naiveBlinn,
            2e-3,
            "as above, every length times 1e4 (squared lengths near 1e8, far from overflow)"),
        new SceneCase(
            7,
            "bump mapping down a sphere's pole",
            bump,
            RESOURCES.resolve("pole-bump.scene"),
            null,
            naiveBump,
            1.0 / 255,
            "examples/bump-mapping/bump-mapping.tree on a UV sphere seen along its axis (the pole "
                + "vertices' tangent frames are degenerate); error of the woven render against "
                + "examples/bump-mapping/reference.frag on the same inputs (unguarded: "
                + "naive-bump-mapping.frag). Normalization: the woven shader's, the prescaled guard for "
                + "the bump normal (through the interpolated frame, no magnitude facts: the pole's "
                + "frames are degenerate), zero-safe for the light vector, plain for the view vector"),
        new SceneCase(
            7,
            "bump mapping down a mirrored sphere's pole",
            bump,
            RESOURCES.resolve("pole-bump-mirrored.scene"),
            null,
            naiveBump,
            1.0 / 255,
            "as above with model scale -1,1,1 (mirrored geometry, handedness flipped)"));
  }

  @TestFactory
  Stream<DynamicTest> scenes() {
    List<DynamicTest> tests = new ArrayList<>();
    List<SceneCase> cases = sceneCases();
    for (int k = 0; k < cases.size(); k++) {
      SceneCase s = cases.get(k);
      String key = String.format(Locale.ROOT, "%02d-s%02d", s.group(), k);
      tests.add(DynamicTest.dynamicTest(s.name(), () -> runScene(key, s)));
    }
    return tests.stream();
  }

  private static RenderJob.Outcome render(Path tree, Path scene, Path reference, Path work)
      throws IOException {
    Diagnostics diagnostics = new Diagnostics();
    RenderJob.Outcome o =
        RenderJob.render(WEAVER, tree, scene, reference, OPTIONS, work, diagnostics);
    assertNotNull(o, () -> diagnostics.list().stream().map(Diagnostic::format).toList().toString());
    return o;
  }

  private static void runScene(String key, SceneCase s) throws IOException {
    Path work = WORK.resolve("scene-" + key);
    RenderJob.Outcome o = render(s.tree(), s.scene(), s.naive(), work);
    RenderedImage expected;
    if (s.baseline() != null) {
      expected = render(s.tree(), s.baseline(), null, work.resolve("baseline")).woven().image();
    } else {
      Path reference = s.tree().resolveSibling("reference.frag");
      expected =
          render(s.tree(), s.scene(), reference, work.resolve("reference")).reference().image();
    }
    Stats guarded = compare(o.woven().image(), expected);
    Stats unguarded = compare(o.reference().image(), expected);
    o.woven().image().writePng(work.resolve("guarded.png"), false);
    o.reference().image().writePng(work.resolve("unguarded.png"), false);
    ROWS.put(
        key,
        new Row(
            s.group(),
            s.name(),
            expected.width() + "x" + expected.height() + " render",
            cell(guarded),
            cell(unguarded),
            "-",
            s.note()));
    assertEquals(0, guarded.nonFinite, s.name() + ": non-finite pixels in the woven render");
    assertTrue(
        guarded.maxAbs <= s.tolerance(), s.name() + ": woven render differs by " + guarded.maxAbs);
  }

  private static Stats compare(RenderedImage a, RenderedImage b) {
    Stats s = new Stats();
    for (int y = 0; y < a.height(); y++) {
      for (int x = 0; x < a.width(); x++) {
        float[] p = b.pixel(x, y);
        s.add(y * a.width() + x, a.pixel(x, y), new double[] {p[0], p[1], p[2], p[3]}, 4);
      }
    }
    return s;
  }

  // ------------------------------------------------------------------ the report

  static final Pattern CASE_LINE =
      Pattern.compile("^\\| (\\d+) \\| ([^|]+) \\|", Pattern.MULTILINE);

  @AfterAll
  static void writeReport() throws IOException {
    if (ROWS.isEmpty()) return;
    Map<String, Row> sorted = new TreeMap<>(ROWS);
    StringBuilder b = new StringBuilder();
    b.append(
        """
        # Numerical hard cases

        Generated by `render-tests/src/test/java/org/shadeweaver/rendertests/hardcases/HardCasesTest.java`
        (`cd render-tests && mvn -B -o test -Dtest=HardCasesTest`, which writes
        `render-tests/target/hardcases/report.md`; `-Dweaver.update=true` copies it here). Every case
        runs on lavapipe under the Khronos validation layer into a 32-bit float target.

        **Sweeps** (groups 1-9): a full-screen quad whose fragment shader reads each pixel's inputs
        with `texelFetch` from float textures (so the GPU and Java see the same floats) and runs the
        library's atom bodies, taken verbatim from `atoms/src/main/resources/weaver/std` through
        `AtomLibrary` and wrapped in functions, chained the way the weaver chains them: that is
        *guarded*. A unit-typed param that arrives without unit length goes first through the
        normalization the weaver chooses by the input's type (`types.registry`: the magnitude facts
        NZ, nonzero, and BND, bounded), the cheapest whose precondition the type proves: plain
        `normalize` (NormalizeNonzeroDirection, NormalizeNonzeroNormal) for a vector known nonzero
        and bounded, the zero-safe guard `v / sqrt(max(dot(v, v), FLT_MIN))`
        (NormalizeBoundedDirection, NormalizeBoundedNormal) for one that may be zero but is not
        extreme, and the prescaled guard (NormalizeDirection, NormalizeNormal: divided by its
        largest component, at least FLT_MIN, first) where the type proves nothing, so that the
        squared length may underflow or overflow. Both guards are branch-free: a zero vector
        stays zero (zero over a positive length), never NaN. Each case's note names the
        normalizations of its chain and why. *Unguarded* is the naive or the paper's formula at
        the same inputs. Both are compared with the library's formula evaluated in double in Java
        at the same inputs.
        **abs** is the largest absolute error over the pixels whose channels are all finite,
        **ULP** the largest error in units in the last place of the expected value rounded to float,
        with 1 as the floor (float ULPs above 1, multiples of 2^-23 below: for unit vectors and
        colours, abs / 1.19e-7), **non-finite** the number of pixels with a NaN or Inf channel.
        **Guard cost**: SPIR-V instructions inside functions after `spirv-opt -O` (labels and
        function declarations not counted) of the guarded shader minus the unguarded one, each
        compiled alone; where the guarded chain also normalizes its inputs, that is in the cost.

        **Scenes** (groups 7 and 10) compare whole renders: the woven shader (guarded) and a
        hand-written naive one (unguarded) against a baseline render, named in the notes.
        **TangentFrames** rows check the mesh tangent generator in Java (no GPU).

        The guarded code must have no non-finite pixel and stay within each case's tolerance (the
        test asserts both); the unguarded numbers are reported, not asserted.

        | group | case | pixels | guarded abs | ULP | non-finite | unguarded abs | ULP | non-finite | guard cost |
        | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |
        """);
    for (Row r : sorted.values()) {
      b.append("| ")
          .append(r.group())
          .append(" | ")
          .append(r.name())
          .append(" | ")
          .append(r.pixels())
          .append(" | ")
          .append(r.guarded())
          .append(" | ")
          .append(r.unguarded().equals("-") ? "- | - | -" : r.unguarded())
          .append(" | ")
          .append(r.cost())
          .append(" |\n");
    }
    b.append("\n## Inputs and notes\n\n");
    for (Row r : sorted.values()) {
      b.append("- **")
          .append(r.group())
          .append(". ")
          .append(r.name())
          .append("**: ")
          .append(r.note())
          .append('\n');
    }
    b.append(FIXES);
    Files.createDirectories(WORK);
    Path report = WORK.resolve("report.md");
    Files.writeString(report, b.toString());
    boolean complete =
        sorted.size() == Cases.all().size() + sceneCases().size() + degenerateMeshes().size();
    if (Boolean.getBoolean("weaver.update")) {
      if (complete) Files.writeString(DOC, b.toString());
      return;
    }
    if (!complete)
      return; // a run of some of the cases only (-Dtest=...#method): no staleness check
    assertTrue(Files.exists(DOC), DOC + " is missing; regenerate it with -Dweaver.update=true");
    assertEquals(
        caseNames(b.toString()),
        caseNames(Files.readString(DOC)),
        DOC + " lists other cases than the test: regenerate it with -Dweaver.update=true");
  }

  private static List<String> caseNames(String markdown) {
    List<String> names = new ArrayList<>();
    Matcher m = CASE_LINE.matcher(markdown);
    while (m.find()) names.add(m.group(1) + " " + m.group(2).strip());
    return names;
  }

  /**
   * The atoms this suite made the library fix, with the guarded numbers of the same cases before
   * the fix (measured with this test on lavapipe, llvmpipe Mesa 22.3.6, before the atoms changed).
   */
  static final String FIXES =
      """

      ## Atoms fixed for these cases

      The guarded numbers of the cases before each fix (same test, same machine, the atoms as they
      were) against after (the table above):

      | atom | before | after | change |
      | --- | --- | --- | --- |
      | NormalizeDirection | group 1 sweep: 224 of 448 pixels NaN or Inf (the zero vector, denormal components, and every length up to 1e-19, whose squared length is flushed to 0), and 0 instead of the unit vector from length 1e20 up (the squared length overflows); light at the surface point: 160 of 320 pixels NaN | 0 non-finite, max abs 8.3e-8 at every length from 1e-38 to 3e38; zero stays zero | `normalize(v)` became: divide by the largest component (at least FLT_MIN), then `inversesqrt` of the squared length where it is positive, else zero (Unity's SafeNormalize keeps zero too; the scaling also fixes tiny and huge vectors). Cost: `normalize` is one SPIR-V instruction, the guarded body 18 (+17 in the group 1 sweep) |
      | NormalizeNormal | reflect about a zero normal: 64 of 512 pixels NaN; degenerate tangent frames: 40 of 256 NaN | 0 non-finite; the zero normal gives R = I and an unlit (zero) normal | the same body as NormalizeDirection |
      | Fresnel | power 0 at base 0 (head-on view): 0.2 (= bias) where bias + scale = 1 is right, error 0.8: lavapipe's pow(0, 0) is 0, and GLSL leaves it undefined | error 0 (pow(x, 0) = 1 everywhere) | base clamped at 1e-37 instead of 0: pow never takes log2(0) |
      | BlinnSpecular | huge shininess (1e10 and up) at the peak: 4 of 128 pixels Inf (N.H one ulp above 1) | 0 non-finite | base of pow clamped to [0, 1] instead of max(.., 0) |
      | PhongSpecular | the same: 10 of 128 pixels Inf | 0 non-finite | base of pow clamped to [0, 1] |

      Left as they were, because the sweeps found them stable: Refract (past the critical angle it
      already returns the reflection, never the paper's zero), Reflect (even in N; an unnormalized
      N is normalized by the weaver before it), ParallaxHeight (offset limiting, no division by
      the view's z), ParallaxOcclusion (slope limited to 10), WardSpecular (roughness and
      denominators bounded), the tangent-space coercions and VaryingBitangent (no division; a
      degenerate frame gives a zero vector, which the normalizations now keep finite), and
      `TangentFrames` (finite unit tangents for every degenerate mesh tried).

      Normalizations chosen by type: the prescaled guard above is now taken only where a vector's
      type proves nothing of its magnitude (the types' facts NZ and BND, `types.registry`); the
      view vector goes through plain `normalize`, the light vector and interpolated normals,
      tangents and tangent-space view vectors through the zero-safe guard, and a normal taken
      through the interpolated tangent frame (group 7) keeps the prescaled guard. Each note above
      names the chain's normalizations. The guarded errors stayed as they were or fell (group 1,
      the light at the surface: 8.6e-8 to 7.9e-8; group 9, Ward: 0.021 to 0.013), with no
      non-finite pixel, and the chains' guard costs fell (the light at the surface: +19 SPIR-V
      instructions to +9; Blinn-Phong's half vector: +71 to +34). Both guards then became
      branch-free: the zero-safe guard `dot(v, v) > 0 ? normalize(v) : v` became
      `v / sqrt(max(dot(v, v), FLT_MIN))`, and the prescaled guard's select on the largest
      component became a division by max(largest component, FLT_MIN) with the scaled squared
      length clamped at 1. Every error above stayed the same, and the guard costs fell again (the
      light at the surface: +9 to +6; Blinn-Phong's half vector: +34 to +28).
      """;
}
