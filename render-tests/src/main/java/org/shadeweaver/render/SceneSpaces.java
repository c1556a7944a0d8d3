package org.shadeweaver.render;

import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.space.SpaceModel;

/**
 * The transforms a render declares unitary (space-free paper, section 2.1: the application places
 * the model and the viewer, so it knows which transforms are rigid), held to what the scene
 * renders. A declaration is a promise the weaver builds on (a dot product moved to object space, a
 * normal taken by the matrix itself instead of its inverse transpose), so a scene that breaks it
 * would render a wrong picture without a word: it is an error instead.
 *
 * <p>The spaces form a chain, tangent - object - world - eye, with one link each: the mesh's
 * tangent frames (T-O), the {@code model} matrix (O-W) and the {@code camera}'s view (W-E). A code
 * {@code X2Y} (or its inverse, the same promise) holds when every link between X and Y is rigid:
 * for a matrix, its upper 3x3 R has {@code R^T R = I} within {@link #TOLERANCE} in every entry
 * (rotations, translations and mirrors pass; scale and shear fail); for the tangent frames, the
 * normal and the tangent are unit and orthogonal within {@link #TOLERANCE} at every vertex.
 */
public final class SceneSpaces {
  /** The largest entry of {@code |R^T R - I|} a rigid transform may have. */
  public static final double TOLERANCE = 1e-5;

  private static final String CHAIN = "TOWE";

  private SceneSpaces() {}

  /**
   * The unitary transforms to weave with: {@code override} (a command line's {@code --unitary})
   * when it is not null, else the scene's {@code unitary} statement. The scene's own codes were
   * checked by {@link SceneParser}; an override's are checked here, each problem reported at the
   * scene statement that breaks it. Null after an error.
   *
   * @param scene the scene
   * @param override the command line's unitary codes, or null
   * @param diagnostics where a broken declaration is reported
   * @return the declared spaces, or null
   */
  public static SpaceModel declared(Scene scene, Set<String> override, Diagnostics diagnostics) {
    if (override == null) return new SpaceModel(scene.unitaryCodes());
    boolean ok = true;
    for (String code : override) {
      if (!SpaceModel.isTransform(code)) {
        diagnostics.error(
            DiagnosticCode.SCENE_BAD_VALUE, new Position(scene.path(), 1, 1), notATransform(code));
        ok = false;
        continue;
      }
      Problem p = problem(scene, code);
      if (p != null) {
        diagnostics.error(
            DiagnosticCode.SCENE_BAD_VALUE, p.at(), "--unitary " + code + ": " + p.message());
        ok = false;
      }
    }
    return ok ? new SpaceModel(new LinkedHashSet<>(override)) : null;
  }

  /** Why {@code code} is no transform code. */
  static String notATransform(String code) {
    return "'"
        + code
        + "' is not a transform code (X2Y with X and Y two of T, O, W, E, such as"
        + " O2W, W2E, T2O)";
  }

  /**
   * Why the scene breaks a declared transform, and the statement at fault.
   *
   * @param message why the transform is not rigid
   * @param at the statement at fault
   */
  public record Problem(String message, Position at) {}

  /**
   * Null when the scene makes transform {@code code} (a valid code) rigid, else why not.
   *
   * @param scene the scene
   * @param code a transform code, such as {@code O2W}
   * @return the problem, or null
   */
  public static Problem problem(Scene scene, String code) {
    int a = CHAIN.indexOf(code.charAt(0));
    int b = CHAIN.indexOf(code.charAt(2));
    for (int link = Math.min(a, b); link < Math.max(a, b); link++) {
      Problem p =
          switch (link) {
            case 0 -> tangentFrames(scene, code);
            case 1 ->
                matrix(
                    scene.model().matrix(),
                    code,
                    "the model transform",
                    scene.model().position(),
                    scene);
            default ->
                matrix(
                    scene.camera().view(),
                    code,
                    "the camera's view",
                    scene.camera().position(),
                    scene);
          };
      if (p != null) return p;
    }
    return null;
  }

  /**
   * The largest entry of {@code |R^T R - I|} for the upper 3x3 R of {@code m}.
   *
   * @param m a matrix
   * @return the deviation; 0 for a rotation
   */
  public static double deviation(Mat4 m) {
    double[] r = m.upper3x3();
    double worst = 0;
    for (int i = 0; i < 3; i++) {
      for (int j = 0; j < 3; j++) {
        double dot = 0;
        for (int k = 0; k < 3; k++) dot += r[3 * i + k] * r[3 * j + k];
        worst = Math.max(worst, Math.abs(dot - (i == j ? 1 : 0)));
      }
    }
    return worst;
  }

  private static Problem matrix(Mat4 m, String code, String what, Position at, Scene scene) {
    double d = deviation(m);
    if (d <= TOLERANCE) return null;
    Position where = at != null ? at : new Position(scene.path(), 1, 1);
    return new Problem(
        "'"
            + code
            + "' is declared unitary, but "
            + what
            + (at == null ? "" : " (line " + at.line() + ")")
            + " is not rigid: its upper 3x3 R has"
            + " R^T R - I up to "
            + fmt(d)
            + " (scale or shear; at most "
            + fmt(TOLERANCE)
            + " allowed)",
        where);
  }

  private static Problem tangentFrames(Scene scene, String code) {
    BadFrame bad = firstBadFrame(scene.mesh());
    if (bad == null) return null;
    return new Problem(
        "'"
            + code
            + "' is declared unitary, but the mesh's tangent frame"
            + " (line "
            + scene.mesh().position().line()
            + ") is not orthonormal at vertex "
            + bad.vertex()
            + ": |N| = "
            + fmt(bad.normalLength())
            + ", |T| = "
            + fmt(bad.tangentLength())
            + ", N.T = "
            + fmt(bad.dot()),
        scene.mesh().position());
  }

  /** The first vertex whose tangent frame is not orthonormal, or null when every one is. */
  private record BadFrame(int vertex, double normalLength, double tangentLength, double dot) {}

  /**
   * Meshes are procedural, so one kind and parameters always give the same frames: the check is
   * made once per mesh, not on every parse (the preview re-reads its scene as it changes, and the
   * fuzzer mutates every other statement of a scene around one mesh).
   */
  private static final Map<List<Object>, Optional<BadFrame>> CHECKED =
      java.util.Collections.synchronizedMap(
          new java.util.LinkedHashMap<>(16, 0.75f, true) {
            @Override
            protected boolean removeEldestEntry(Map.Entry<List<Object>, Optional<BadFrame>> e) {
              return size() > 32;
            }
          });

  private static BadFrame firstBadFrame(Scene.MeshSpec spec) {
    List<Object> key = List.of(spec.kind(), new java.util.TreeMap<>(spec.parameters()));
    Optional<BadFrame> known = CHECKED.get(key);
    if (known != null) return known.orElse(null);
    BadFrame bad = null;
    Mesh mesh = MeshBuilder.of(spec);
    for (int i = 0; i < mesh.vertexCount() && bad == null; i++) {
      double[] n = mesh.normal(i);
      double[] t4 = mesh.tangent(i);
      double[] t = {t4[0], t4[1], t4[2]};
      double ln = Vectors.length(n);
      double lt = Vectors.length(t);
      double nt = Vectors.dot(n, t);
      if (Math.abs(ln - 1) > TOLERANCE
          || Math.abs(lt - 1) > TOLERANCE
          || Math.abs(nt) > TOLERANCE) {
        bad = new BadFrame(i, ln, lt, nt);
      }
    }
    CHECKED.put(key, Optional.ofNullable(bad));
    return bad;
  }

  private static String fmt(double d) {
    return String.format(Locale.ROOT, "%.3g", d);
  }
}
