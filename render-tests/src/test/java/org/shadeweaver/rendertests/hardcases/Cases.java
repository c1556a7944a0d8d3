package org.shadeweaver.rendertests.hardcases;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.shadeweaver.render.Texture;

/**
 * The full-screen sweeps of the numerical hard cases (issue 5), groups 1-9. Each guarded variant
 * runs the library's atom bodies in the order the weaver chains them (a unit-typed param that
 * arrives without unit length goes first through the normalization the weaver chooses for the
 * input's type: plain normalize, the zero-safe or the prescaled guard, named in each note); each
 * unguarded variant is the naive or the paper's formula. The references evaluate the library's
 * formula in double at the same float inputs.
 */
final class Cases {
  private Cases() {}

  static List<SweepCase> all() {
    List<SweepCase> c = new ArrayList<>();
    c.add(normalizeDirection().normalization(PRESCALED_ANY));
    c.add(lightAtSurface().normalization(ZERO_SAFE_LIGHT));
    c.add(fresnelUnnormalized(true).normalization(PLAIN_VIEW + "; " + PRESCALED_BUMP));
    c.add(fresnelUnnormalized(false).normalization("none: the atom's body alone"));
    c.add(fresnelAtCosines().normalization(PLAIN_VIEW + "; " + PRESCALED_BUMP));
    c.add(refract().normalization("none: the unit inputs are given"));
    c.add(reflect().normalization(PRESCALED_BUMP + ", here down to |N| = 0"));
    c.add(
        halfVector().normalization(ZERO_SAFE_NORMAL + "; " + ZERO_SAFE_LIGHT + "; " + PLAIN_VIEW));
    c.add(
        tangentFrame()
            .normalization(
                PRESCALED_BUMP
                    + ": the zero frames and the 1e-20 tangent of "
                    + "this case are why (the zero-safe guard would make the normal 0.11 long, not unit: its "
                    + "squared length underflows to 0 and is clamped to FLT_MIN)"));
    c.add(parallaxHeight().normalization(ZERO_SAFE_VIEW_T));
    c.add(parallaxOcclusion().normalization(ZERO_SAFE_VIEW_T));
    c.add(blinnPeak().normalization(ZERO_SAFE_NORMAL + "; " + ZERO_SAFE_LIGHT + "; " + PLAIN_VIEW));
    c.add(phongPeak().normalization(ZERO_SAFE_NORMAL + "; " + ZERO_SAFE_LIGHT + "; " + PLAIN_VIEW));
    c.add(wardPeak().normalization(ZERO_SAFE_LIGHT + "; " + PLAIN_VIEW));
    return c;
  }

  // Which normalization the weaver chooses for each input of the chains below, and why: the
  // cheapest whose param the input's type satisfies (types.registry, the magnitude facts).
  static final String PRESCALED_ANY =
      "the prescaled guard NormalizeDirection, the weaver's choice "
          + "for a direction whose type has no magnitude facts (VEC3_VEC: a uniform, a user atom's "
          + "output); zero, denormal and huge vectors, this case, are what it is for";
  static final String ZERO_SAFE_LIGHT =
      "the light vector through the zero-safe guard "
          + "NormalizeBoundedDirection: LightVector returns VEC3_BND_W_VEC, a difference of two points, "
          + "which may be zero (the light at the surface point) but is not extreme";
  static final String PLAIN_VIEW =
      "the view vector through plain normalize "
          + "(NormalizeNonzeroDirection): vIncoming_w is VEC3_NZ_BND_W_VEC, at least the near-plane "
          + "distance long";
  static final String ZERO_SAFE_NORMAL =
      "the interpolated normal through the zero-safe guard "
          + "NormalizeBoundedNormal: VaryingNormal returns VEC3_BND_O_NOR (unit or zero at the vertices)";
  static final String PRESCALED_BUMP =
      "the normal through the prescaled guard NormalizeNormal, as "
          + "for a tangent-space normal taken to object space by the interpolated frame "
          + "(NormalTangentToObject resets the magnitude facts: the frame may be degenerate)";
  static final String ZERO_SAFE_VIEW_T =
      "the tangent-space view vector through the zero-safe guard "
          + "NormalizeBoundedDirection: VaryingViewTangent returns VEC3_BND_T_VEC (the view vector "
          + "projected on the mesh's unit or degenerate frame)";

  /** Deterministic per-case random numbers. */
  private static Random random(int seed, int x, int y) {
    return new Random(seed * 1_000_003L + y * 7919L + x);
  }

  // ---------------------------------------------------------------- 1. normalize

  static final double[] MAGNITUDES = {
    0, 1e-45, 1e-40, 1.2e-38, 1e-30, 1e-20, 1e-19, 1e-10, 1, 1e10, 1e19, 1e20, 1e30, 3e38
  };

  static SweepCase normalizeDirection() {
    int w = 32;
    return new SweepCase(
        1,
        "NormalizeDirection of zero, denormal and huge vectors",
        w,
        MAGNITUDES.length,
        1,
        (x, y) -> {
          float[] in = new float[16];
          double[] d = x < 3 ? axis(x) : x < 6 ? D.neg(axis(x - 3)) : D.randomUnit(random(1, x, 0));
          D.put(in, 0, D.scale(d, MAGNITUDES[y]));
          return in;
        },
        in -> D.normalize(D.v3(in, 0)),
        List.of("NormalizeDirection"),
        "",
        """
        vec3 u;
        atom_NormalizeDirection(in0.xyz, u);
        result = vec4(u, 0.0);
        """,
        "result = vec4(normalize(in0.xyz), 0.0);",
        3,
        1e-6,
        List.of(),
        "rows: |v| = 0, 1e-45, 1e-40 (denormal components), 1.2e-38, 1e-30, 1e-20, 1e-19 "
            + "(squared length below FLT_MIN), 1e-10, 1, 1e10, 1e19, 1e20 (squared length "
            + "overflows), 1e30, 3e38; 32 directions (axes and random). Expected: the unit vector, "
            + "and 0 for the zero vector (denormal components read as 0: Vulkan allows the flush, "
            + "lavapipe does it)");
  }

  private static double[] axis(int i) {
    double[] a = new double[3];
    a[i] = 1;
    return a;
  }

  static final double[] SCALES = {1e-4, 1e-2, 1, 1e2, 1e4};

  static SweepCase lightAtSurface() {
    int w = 32;
    return new SweepCase(
        1,
        "LightVector, NormalizeBoundedDirection, Lambert with the light at the surface point",
        w,
        SCALES.length * 2,
        2,
        (x, y) -> {
          Random r = random(2, x, y);
          double s = SCALES[y / 2];
          double[] p = D.scale(D.randomUnit(r), s * r.nextDouble());
          if (y % 2 == 1) p = new double[] {0, 0, 0};
          float[] in = new float[16];
          D.put(in, 1, p);
          float[] sp = {in[4], in[5], in[6]};
          float[] lp = sp.clone();
          switch (x % 4) {
            case 0 -> {}
            case 1 -> {
              for (int k = 0; k < 3; k++) lp[k] = Math.nextUp(sp[k]);
            }
            case 2 -> {
              for (int k = 0; k < 3; k++) lp[k] = sp[k] + 16 * Math.ulp(sp[k]);
            }
            default -> {
              double[] q = D.add(p, D.scale(D.randomUnit(r), 0.1 * s));
              for (int k = 0; k < 3; k++) lp[k] = (float) q[k];
            }
          }
          System.arraycopy(lp, 0, in, 0, 3);
          return in;
        },
        in -> {
          double[] l = D.normalize(D.sub(D.v3(in, 0), D.v3(in, 1)));
          return new double[] {l[0], l[1], l[2], Math.max(l[2], 0)};
        },
        List.of("LightVector", "NormalizeBoundedDirection", "Lambert"),
        "",
        """
        vec3 toLight;
        atom_LightVector(in0.xyz, in1.xyz, toLight);
        vec3 L;
        atom_NormalizeBoundedDirection(toLight, L);
        vec3 diffuse;
        atom_Lambert(vec3(0.0, 0.0, 1.0), L, vec3(1.0), diffuse);
        result = vec4(L, diffuse.r);
        """,
        """
        vec3 L = normalize(in0.xyz - in1.xyz);
        result = vec4(L, max(dot(vec3(0.0, 0.0, 1.0), L), 0.0));
        """,
        4,
        1e-6,
        List.of(),
        "surface points at scales 1e-4 to 1e4 (and the origin, odd rows); the light exactly at the "
            + "point, 1 ulp and 16 ulp away per component, or 0.1 scale away; N = +Z. Outputs L and "
            + "the Lambert term");
  }

  // ---------------------------------------------------------------- 2, 3. pow and Fresnel

  static final double[][] FRESNEL = {
    {0.1, 0.9, 5}, {0.1, 0.9, 3}, {0, 1, 1.5}, {0.1, 0.9, 0.5}, {0, 1, 1}, {0.2, 0.8, 0}
  };

  static SweepCase fresnelUnnormalized(boolean chain) {
    int w = 32;
    String paper =
        "result = vec4(max(0.0, min(1.0, in2.x + in2.y * pow(1.0 + dot(in0.xyz, in1.xyz), in2.z))));";
    return new SweepCase(
            2,
            chain
                ? "Fresnel of unnormalized I and N, the woven chain"
                : "Fresnel body alone on unnormalized I and N",
            w,
            FRESNEL.length * 2,
            3,
            (x, y) -> {
              Random r = random(3, x, y);
              double[] n = D.randomUnit(r);
              double[] i =
                  D.neg(D.tilt(n, D.perpendicular(n, r), x < 4 ? 0 : 1.4 * r.nextDouble()));
              double li = y % 2 == 0 ? 0.25 + 3 * r.nextDouble() : 1 + 0.01 * r.nextDouble();
              double ln = y % 2 == 0 ? 0.25 + 3 * r.nextDouble() : 1 + 0.01 * r.nextDouble();
              float[] in = new float[16];
              D.put(in, 0, D.scale(i, li));
              D.put(in, 1, D.scale(n, ln));
              D.put(in, 2, FRESNEL[y / 2]);
              return in;
            },
            in -> {
              double[] i = D.v3(in, 0);
              double[] n = D.v3(in, 1);
              if (chain) {
                i = D.normalize(i);
                n = D.normalize(n);
              }
              double base = Math.max(1 + D.dot(i, n), 0);
              return D.rgb(D.clamp(in[8] + in[9] * D.pow(base, in[10]), 0, 1));
            },
            chain
                ? List.of("NormalizeNonzeroDirection", "NormalizeNormal", "Fresnel")
                : List.of("Fresnel"),
            "",
            chain
                ? """
            vec3 I;
            atom_NormalizeNonzeroDirection(in0.xyz, I);
            vec3 N;
            atom_NormalizeNormal(in1.xyz, N);
            float f;
            atom_Fresnel(I, N, in2.x, in2.y, in2.z, f);
            result = vec4(f);
            """
                : """
            float f;
            atom_Fresnel(in0.xyz, in1.xyz, in2.x, in2.y, in2.z, f);
            result = vec4(f);
            """,
            paper,
            1,
            1e-5,
            List.of(),
            "|I| and |N| in [0.25, 3.25] (even rows) or [1, 1.01] (odd rows), I facing N, 4 head-on "
                + "columns; (bias, scale, power) = (0.1, 0.9, 5), (0.1, 0.9, 3), (0, 1, 1.5), "
                + "(0.1, 0.9, 0.5), (0, 1, 1), (0.2, 0.8, 0). Unguarded: the paper's "
                + "max(0, min(1, bias + scale * pow(1 + I.N, power))) on the raw inputs"
                + (chain
                    ? ""
                    : "; guarded: the atom's body alone on the raw inputs (its clamp of the base)")
                + ". Near base 0, pow(base, 0.5) amplifies the base's rounding (1.2e-7 gives 3.5e-4): the "
                + "expected value is the formula's range over the base +- 4 ulps")
        .withAlternative(in -> fresnelInterval(in, chain));
  }

  /** Rounding of a unit-vector dot product after the normalizations: 8 float ulps of 1. */
  static final double DOT_ROUNDING = 8 * Math.ulp(1f) / 2;

  /** The Fresnel formula over the base's rounding interval, for pow's conditioning near 0. */
  static double[] fresnelInterval(float[] in, boolean normalize) {
    double[] i = D.v3(in, 0);
    double[] n = D.v3(in, 1);
    if (normalize) {
      i = D.normalize(i);
      n = D.normalize(n);
    }
    double b = 1 + D.dot(i, n);
    double delta = DOT_ROUNDING * (1 + D.length(i) * D.length(n));
    double lo = D.clamp(in[8] + in[9] * D.pow(Math.max(b - delta, 0), in[10]), 0, 1);
    double hi = D.clamp(in[8] + in[9] * D.pow(Math.max(b + delta, 0), in[10]), 0, 1);
    return new double[] {lo, hi};
  }

  static final double[] COSINES = {-1e-3, 0, 1e-6, 1, 1 + 1e-6};

  static SweepCase fresnelAtCosines() {
    int w = COSINES.length * 4;
    return new SweepCase(
            3,
            "Fresnel at cos(theta) -1e-3, 0, 1e-6, 1, 1+1e-6",
            w,
            FRESNEL.length,
            3,
            (x, y) -> {
              Random r = random(4, x, y);
              double c = COSINES[x % COSINES.length];
              double[] n = x < COSINES.length ? D.of(0, 0, 1) : D.randomUnit(r);
              double[] t = D.perpendicular(n, r);
              double s = Math.sqrt(Math.max(1 - c * c, 0));
              double[] i = D.sub(D.scale(t, s), D.scale(n, c));
              float[] in = new float[16];
              D.put(in, 0, i);
              D.put(in, 1, n);
              D.put(in, 2, FRESNEL[y]);
              return in;
            },
            in -> {
              double base =
                  Math.max(1 + D.dot(D.normalize(D.v3(in, 0)), D.normalize(D.v3(in, 1))), 0);
              return D.rgb(D.clamp(in[8] + in[9] * D.pow(base, in[10]), 0, 1));
            },
            List.of("NormalizeNonzeroDirection", "NormalizeNormal", "Fresnel"),
            "",
            """
        vec3 I;
        atom_NormalizeNonzeroDirection(in0.xyz, I);
        vec3 N;
        atom_NormalizeNormal(in1.xyz, N);
        float f;
        atom_Fresnel(I, N, in2.x, in2.y, in2.z, f);
        result = vec4(f);
        """,
            "result = vec4(max(0.0, min(1.0, in2.x + in2.y * pow(1.0 + dot(normalize(in0.xyz), normalize(in1.xyz)), in2.z))));",
            1,
            1e-5,
            List.of(),
            "cos(theta) = -I.N per column (N = +Z in the first 5 columns, random after), I = "
                + "sin(theta) T - cos(theta) N (|I| > 1 at 1+1e-6); rows: the (bias, scale, power) "
                + "of group 2. Unguarded: the paper's atom (appendix lines 126-128), normalize inside; "
                + "the expected value is the formula's range over the base +- 4 ulps, as in group 2")
        .withAlternative(in -> fresnelInterval(in, true));
  }

  // ---------------------------------------------------------------- 4. refraction

  static final double[] ETAS = {1.5, 1 / 1.5, 1.33, 1 / 1.33, 1.0};

  static SweepCase refract() {
    int w = 64;
    String paper =
        """
        vec3 paperRefract(vec3 I, vec3 N, float etaRatio) {
            float cosI = dot(-I, N);
            float cosT2 = 1.0 - etaRatio * etaRatio * (1.0 - cosI * cosI);
            vec3 T = etaRatio * I + (etaRatio * cosI - sqrt(abs(cosT2))) * N;
            return T * vec3(cosT2 > 0.0);
        }
        """;
    return new SweepCase(
            4,
            "Refract through total internal reflection, incidence up to 89.99 deg",
            w,
            ETAS.length * 2,
            3,
            (x, y) -> {
              Random r = random(5, x, y);
              double eta = ETAS[y / 2];
              double theta;
              if (x < 56) {
                theta = Math.toRadians(89.99 * x / 55.0);
              } else {
                double critical = eta > 1 ? Math.asin(1 / eta) : Math.toRadians(89.99);
                double[] d = {-1e-2, -1e-4, -1e-6, 0, 1e-6, 1e-4, 1e-2, 0.5};
                theta = Math.min(critical + Math.toRadians(d[x - 56]), Math.toRadians(89.99));
              }
              double[] n = y % 2 == 0 ? D.of(0, 0, 1) : D.randomUnit(r);
              double[] i = D.tilt(D.neg(n), D.perpendicular(n, r), theta);
              float[] in = new float[16];
              D.put(in, 0, i);
              D.put(in, 1, n);
              in[8] = (float) eta;
              return in;
            },
            in -> {
              double[] i = D.v3(in, 0);
              double[] n = D.v3(in, 1);
              double eta = in[8];
              double cosI = -D.dot(i, n);
              double cosT2 = 1 - eta * eta * (1 - cosI * cosI);
              double[] t =
                  cosT2 <= 0
                      ? D.reflect(i, n)
                      : D.add(D.scale(i, eta), D.scale(n, eta * cosI - Math.sqrt(cosT2)));
              return new double[] {t[0], t[1], t[2], D.length(t)};
            },
            List.of("Refract"),
            paper,
            """
        vec3 T;
        atom_Refract(in0.xyz, in1.xyz, in2.x, T);
        result = vec4(T, length(T));
        """,
            """
        vec3 T = normalize(paperRefract(in0.xyz, in1.xyz, in2.x));
        result = vec4(T, length(T));
        """,
            4,
            2e-3,
            List.of(),
            "eta = 1.5, 1/1.5, 1.33, 1/1.33, 1 (N = +Z even rows, random odd rows); incidence 0 to "
                + "89.99 deg in 56 steps, then the critical angle -1e-2, -1e-4, -1e-6, 0, +1e-6, +1e-4, "
                + "+1e-2, +0.5 deg. Outputs the direction and its length. Unguarded: the paper's "
                + "refract (zero past the critical angle) and its Refract atom's normalize. The guarded "
                + "error is largest at the critical angle, where sqrt(cosT2) has an unbounded derivative; "
                + "where |cosT2| < 1e-6 (within the inputs' rounding of the critical angle) either branch "
                + "counts as right")
        .withAlternative(
            in -> {
              double[] i = D.v3(in, 0);
              double[] n = D.v3(in, 1);
              double eta = in[8];
              double cosI = -D.dot(i, n);
              double cosT2 = 1 - eta * eta * (1 - cosI * cosI);
              if (Math.abs(cosT2) >= 1e-6) return null;
              double[] t =
                  cosT2 > 0
                      ? D.reflect(i, n)
                      : D.add(
                          D.scale(i, eta), D.scale(n, eta * cosI - Math.sqrt(Math.max(cosT2, 0))));
              return new double[] {t[0], t[1], t[2], D.length(t)};
            });
  }

  // ---------------------------------------------------------------- 5. reflection

  static final double[] NORMAL_LENGTHS = {0, 1e-3, 0.1, 0.5, 1, 2, 10, 1e4};

  static SweepCase reflect() {
    int w = 32;
    return new SweepCase(
        5,
        "Reflect about unnormalized and back-facing normals",
        w,
        NORMAL_LENGTHS.length * 2,
        2,
        (x, y) -> {
          Random r = random(6, x, y);
          double[] n = D.randomUnit(r);
          double[] i = D.tilt(D.neg(n), D.perpendicular(n, r), 1.5 * r.nextDouble());
          double s = NORMAL_LENGTHS[y / 2] * (y % 2 == 0 ? 1 : -1);
          float[] in = new float[16];
          D.put(in, 0, i);
          D.put(in, 1, D.scale(n, s));
          return in;
        },
        in -> {
          double[] r = D.reflect(D.v3(in, 0), D.normalize(D.v3(in, 1)));
          return new double[] {r[0], r[1], r[2], 0};
        },
        List.of("NormalizeNormal", "Reflect"),
        "",
        """
        vec3 N;
        atom_NormalizeNormal(in1.xyz, N);
        vec3 R;
        atom_Reflect(in0.xyz, N, R);
        result = vec4(R, 0.0);
        """,
        "result = vec4(reflect(in0.xyz, in1.xyz), 0.0);",
        3,
        1e-6,
        List.of(),
        "|N| = 0, 1e-3, 0.1, 0.5, 1, 2, 10, 1e4, facing I (even rows) or back-facing (odd rows); "
            + "unit I at 0 to 86 deg. Unguarded: reflect(I, N) with the raw normal. Reflection is "
            + "even in N, so a back-facing normal is harmless; an unnormalized one is not");
  }

  // ---------------------------------------------------------------- 6. half vector

  static final double[] EPSILONS = {0, 1e-7, 3e-7, 3e-6, 1e-5, 1e-4, 1e-3, 1e-1};

  static SweepCase halfVector() {
    int w = 32;
    return new SweepCase(
            6,
            "BlinnSpecular half vector at L = -V and within epsilon",
            w,
            EPSILONS.length * 2,
            4,
            (x, y) -> {
              Random r = random(7, x, y);
              double[] n = x < 16 ? D.of(0, 0, 1) : D.randomUnit(r);
              double[] v = D.randomUnit(r);
              double[] l =
                  D.normalize(D.add(D.neg(v), D.scale(D.perpendicular(v, r), EPSILONS[y / 2])));
              float[] in = new float[16];
              D.put(in, 0, n);
              D.put(in, 1, l);
              D.put(in, 2, D.neg(v));
              in[12] = y % 2 == 0 ? 32 : 1;
              return in;
            },
            in -> {
              double[] n = D.normalize(D.v3(in, 0));
              double[] l = D.normalize(D.v3(in, 1));
              double[] i = D.normalize(D.v3(in, 2));
              double[] h = D.sub(l, i);
              double h2 = D.dot(h, h);
              h = h2 > 1e-12 ? D.scale(h, 1 / Math.sqrt(h2)) : n;
              double hl = D.pow(D.clamp(D.dot(n, h), 0, 1), Math.max(in[12], 1e-4));
              return D.rgb(D.dot(n, l) > 0 ? hl : 0);
            },
            List.of(
                "NormalizeBoundedNormal",
                "NormalizeBoundedDirection",
                "NormalizeNonzeroDirection",
                "BlinnSpecular"),
            "",
            """
        vec3 N;
        atom_NormalizeBoundedNormal(in0.xyz, N);
        vec3 L;
        atom_NormalizeBoundedDirection(in1.xyz, L);
        vec3 I;
        atom_NormalizeNonzeroDirection(in2.xyz, I);
        vec3 s;
        atom_BlinnSpecular(N, L, I, vec3(1.0), in3.x, s);
        result = vec4(s, 0.0);
        """,
            """
        vec3 H = normalize(in1.xyz - in2.xyz);
        float highlight = pow(max(dot(in0.xyz, H), 0.0), in3.x);
        result = vec4(dot(in0.xyz, in1.xyz) > 0.0 ? highlight : 0.0);
        """,
            1,
            0.5,
            List.of(),
            "V random over the sphere (so half the views are below the surface, where N.L > 0 at "
                + "L = -V), L = normalize(-V + eps P), P perpendicular to V, eps = 0, 1e-7, 3e-7, 3e-6, "
                + "1e-5, 1e-4, 1e-3, 0.1; shininess 32 (even rows) and 1 (odd rows); N = +Z or random. "
                + "Unguarded: pow(max(N.normalize(L + V), 0), s) where N.L > 0. The guarded error near "
                + "eps 3e-6 is the conditioning of H (the float inputs' rounding, 6e-8, over eps), "
                + "not the guard; where |L + V|^2 is within a factor 10 of the threshold 1e-12 either "
                + "branch counts as right")
        .withAlternative(
            in -> {
              double[] n = D.normalize(D.v3(in, 0));
              double[] l = D.normalize(D.v3(in, 1));
              double[] i = D.normalize(D.v3(in, 2));
              double[] h = D.sub(l, i);
              double h2 = D.dot(h, h);
              if (h2 < 1e-13 || h2 > 1e-11) return null;
              h = h2 > 1e-12 ? n : D.scale(h, 1 / Math.sqrt(h2));
              double hl = D.pow(D.clamp(D.dot(n, h), 0, 1), Math.max(in[12], 1e-4));
              return D.rgb(D.dot(n, l) > 0 ? hl : 0);
            });
  }

  // ---------------------------------------------------------------- 7. tangent frames

  static final String[] FRAMES = {
    "orthonormal",
    "mirrored (w = -1)",
    "zero tangent",
    "tangent parallel to N",
    "tangent anti-parallel to N",
    "zero normal",
    "zero tangent and normal",
    "tangent of length 1e-20"
  };

  static SweepCase tangentFrame() {
    int w = 32;
    return new SweepCase(
        7,
        "Tangent-space normal to object space with degenerate frames",
        w,
        FRAMES.length,
        3,
        (x, y) -> {
          Random r = random(8, x, y);
          double[] n = D.randomUnit(r);
          double[] t = D.perpendicular(n, r);
          double handed = 1;
          switch (y) {
            case 1 -> handed = -1;
            case 2 -> t = new double[3];
            case 3 -> t = n.clone();
            case 4 -> t = D.neg(n);
            case 5 -> n = new double[3];
            case 6 -> {
              t = new double[3];
              n = new double[3];
            }
            case 7 -> t = D.scale(t, 1e-20);
            default -> {}
          }
          double[] nt =
              x == 0
                  ? D.of(0, 0, 1)
                  : x == 1
                      ? D.of(1, 0, 0)
                      : x == 2
                          ? D.of(0, 1, 0)
                          : D.normalize(D.add(D.of(0, 0, 1), D.scale(D.randomUnit(r), 0.8)));
          float[] in = new float[16];
          D.put(in, 0, t[0], t[1], t[2], handed);
          D.put(in, 1, n);
          D.put(in, 2, nt);
          return in;
        },
        in -> {
          double[] t = D.v3(in, 0);
          double[] n = D.v3(in, 1);
          double[] nt = D.v3(in, 2);
          double[] b = D.scale(D.cross(n, t), in[3]);
          double[] o = D.add(D.add(D.scale(t, nt[0]), D.scale(b, nt[1])), D.scale(n, nt[2]));
          double[] u = D.normalize(o);
          return new double[] {u[0], u[1], u[2], 0};
        },
        List.of("VaryingBitangent", "NormalTangentToObject", "NormalizeNormal"),
        "",
        """
        vec3 bitangent;
        atom_VaryingBitangent(in1.xyz, in0, bitangent);
        vec3 n;
        atom_NormalTangentToObject(in2.xyz, in0.xyz, bitangent, in1.xyz, n);
        vec3 u;
        atom_NormalizeNormal(n, u);
        result = vec4(u, 0.0);
        """,
        """
        vec3 bitangent = cross(in1.xyz, in0.xyz) * in0.w;
        result = vec4(normalize(mat3(in0.xyz, bitangent, in1.xyz) * in2.xyz), 0.0);
        """,
        3,
        2e-6,
        List.of(),
        "rows: "
            + String.join(", ", FRAMES)
            + "; columns: tangent-space normals +Z, +X, +Y and "
            + "random ones within 53 deg of +Z. The chain is VaryingBitangent (vertex atom, run "
            + "here per pixel), NormalTangentToObject and NormalizeNormal. A frame that maps the "
            + "normal to zero gives the zero normal (unlit), never NaN");
  }

  // ---------------------------------------------------------------- 8. parallax

  static final double[] VIEW_Z = {1, 0.1, 1e-3, 0, -0.1, -1};

  static Texture height(double alpha) {
    return new Texture(1, 1, 1, new float[] {0, 0, 0, (float) alpha});
  }

  private static float[] parallaxInputs(int seed, int x, int y) {
    Random r = random(seed, x, y);
    double z = VIEW_Z[y / 2];
    double phi = 2 * Math.PI * r.nextDouble();
    double s = Math.sqrt(1 - z * z);
    double length = y % 2 == 0 ? 1 : 0.01 + 100 * r.nextDouble();
    double[] v = D.scale(D.of(s * Math.cos(phi), s * Math.sin(phi), z), length);
    float[] in = new float[16];
    D.put(in, 0, v);
    D.put(in, 1, r.nextDouble(), r.nextDouble(), 0.04, -0.02);
    return in;
  }

  static SweepCase parallaxHeight() {
    int w = 32;
    float h = 0.6f;
    return new SweepCase(
        8,
        "ParallaxHeight at grazing view",
        w,
        VIEW_Z.length * 2,
        2,
        (x, y) -> parallaxInputs(9, x, y),
        in -> {
          double[] v = D.normalize(D.v3(in, 0));
          double bump = ((double) h + in[7]) * in[6];
          return new double[] {bump * v[0] + in[4], bump * v[1] + in[5]};
        },
        List.of("NormalizeBoundedDirection", "ParallaxHeight"),
        "",
        """
        vec3 V;
        atom_NormalizeBoundedDirection(in0.xyz, V);
        vec2 uv;
        atom_ParallaxHeight(in1.xy, V, heightTex, in1.z, in1.w, uv);
        result = vec4(uv, 0.0, 0.0);
        """,
        """
        vec3 V = normalize(in0.xyz);
        float bump = (texture(heightTex, in1.xy).a + in1.w) * in1.z;
        result = vec4(bump * V.xy / V.z + in1.xy, 0.0, 0.0);
        """,
        2,
        1e-6,
        List.of(new SweepCase.Sampler("heightTex", 6, height(h))),
        "tangent-space view z = 1, 0.1, 1e-3, 0, -0.1, -1, unit (even rows) or of length 0.01 to "
            + "100 (odd rows), random azimuth and texture coordinate; bumpScale 0.04, bumpBias "
            + "-0.02, constant height 0.6. Unguarded: Kaneko et al.'s shift, divided by the view's z");
  }

  static SweepCase parallaxOcclusion() {
    int w = 32;
    float h = 0.7f;
    String naive =
        Sweep.function("ParallaxOcclusion")
            .replace("atom_ParallaxOcclusion", "naiveOcclusion")
            .replace("max(toEye_t.z, 0.1)", "toEye_t.z");
    return new SweepCase(
        8,
        "ParallaxOcclusion at grazing view",
        w,
        VIEW_Z.length * 2,
        2,
        (x, y) -> parallaxInputs(10, x, y),
        in -> {
          double[] v = D.normalize(D.v3(in, 0));
          double scale = in[6];
          int layers = 32;
          double layerDepth = 1.0 / layers;
          double sx = v[0] / Math.max(v[2], 0.1) * scale * layerDepth;
          double sy = v[1] / Math.max(v[2], 0.1) * scale * layerDepth;
          double px = in[4];
          double py = in[5];
          double prevGap = 0;
          boolean hit = false;
          double ox = in[4];
          double oy = in[5];
          for (int i = 0; i <= layers; i++) {
            double cx = in[4] - sx * i;
            double cy = in[5] - sy * i;
            double gap = (1 - h) - layerDepth * i;
            if (!hit && gap <= 0) {
              double t = i == 0 ? 1 : prevGap / (prevGap - gap);
              ox = px + (cx - px) * t;
              oy = py + (cy - py) * t;
              hit = true;
            }
            px = cx;
            py = cy;
            prevGap = gap;
          }
          return new double[] {ox, oy};
        },
        List.of("NormalizeBoundedDirection", "ParallaxOcclusion"),
        naive,
        """
        vec3 V;
        atom_NormalizeBoundedDirection(in0.xyz, V);
        vec2 uv;
        atom_ParallaxOcclusion(in1.xy, V, heightTex, in1.z, uv);
        result = vec4(uv, 0.0, 0.0);
        """,
        """
        vec2 uv;
        naiveOcclusion(in1.xy, normalize(in0.xyz), heightTex, in1.z, uv);
        result = vec4(uv, 0.0, 0.0);
        """,
        2,
        1e-6,
        List.of(new SweepCase.Sampler("heightTex", 6, height(h))),
        "the inputs of ParallaxHeight, constant height 0.7 (the march hits at layer 10). Unguarded: "
            + "the atom's body with its slope limit max(z, 0.1) replaced by z");
  }

  // ---------------------------------------------------------------- 9. overflowing peaks

  static final double[] SHININESS = {1, 128, 1e4, 1e6, 1e10, 1e20, 1e30, 3.4e38};
  static final double[] PEAK_ANGLES = {0, 0, 0, 0, 1e-2, 3e-2, 0.1, 0.3};

  /**
   * N, L and I (eye to surface) with the highlight direction at angle PEAK_ANGLES[x % 8] from its
   * peak.
   */
  private static float[] peakInputs(boolean phong, int seed, int x, int y) {
    Random r = random(seed, x, y);
    double[] n = x % 8 == 1 ? D.of(0, 0, 1) : D.randomUnit(r);
    double[] peak;
    double[] l;
    double alpha = PEAK_ANGLES[x % 8];
    if (phong) {
      l = D.tilt(n, D.perpendicular(n, r), 0.3 + r.nextDouble());
      peak = D.reflect(D.neg(l), n);
    } else {
      l = null;
      peak = n;
    }
    double[] v = D.tilt(peak, D.perpendicular(peak, r), alpha);
    if (!phong) l = D.tilt(v, D.perpendicular(v, r), x < 8 ? 0 : 0.2);
    if (!phong && x >= 8) {
      // L and V symmetric about the tilted half vector v
      double[] p = D.perpendicular(v, r);
      l = D.tilt(v, p, 0.2);
      v = D.tilt(v, p, -0.2);
    }
    float[] in = new float[16];
    double[] nf = x % 8 == 2 ? D.scale(n, 1 + 1.2e-7) : x % 8 == 3 ? D.scale(n, 1 - 6e-8) : n;
    D.put(in, 0, nf);
    D.put(in, 1, l);
    D.put(in, 2, D.neg(v));
    in[12] = (float) SHININESS[y];
    return in;
  }

  static SweepCase blinnPeak() {
    return new SweepCase(
            9,
            "BlinnSpecular peak at huge shininess",
            16,
            SHININESS.length,
            4,
            (x, y) -> peakInputs(false, 11, x, y),
            in -> {
              double[] n = D.normalize(D.v3(in, 0));
              double[] l = D.normalize(D.v3(in, 1));
              double[] i = D.normalize(D.v3(in, 2));
              double[] h = D.normalize(D.sub(l, i));
              double hl = D.pow(D.clamp(D.dot(n, h), 0, 1), Math.max(in[12], 1e-4));
              return D.rgb(D.dot(n, l) > 0 ? hl : 0);
            },
            List.of(
                "NormalizeBoundedNormal",
                "NormalizeBoundedDirection",
                "NormalizeNonzeroDirection",
                "BlinnSpecular"),
            "",
            """
        vec3 N;
        atom_NormalizeBoundedNormal(in0.xyz, N);
        vec3 L;
        atom_NormalizeBoundedDirection(in1.xyz, L);
        vec3 I;
        atom_NormalizeNonzeroDirection(in2.xyz, I);
        vec3 s;
        atom_BlinnSpecular(N, L, I, vec3(1.0), in3.x, s);
        result = vec4(s, 0.0);
        """,
            """
        vec3 N = normalize(in0.xyz);
        vec3 L = normalize(in1.xyz);
        vec3 H = normalize(L - normalize(in2.xyz));
        float highlight = pow(max(dot(N, H), 0.0), in3.x);
        result = vec4(dot(N, L) > 0.0 ? highlight : 0.0);
        """,
            1,
            1e-3,
            List.of(),
            peakNote("N.H"))
        .withAlternative(
            in -> {
              double[] n = D.normalize(D.v3(in, 0));
              double[] l = D.normalize(D.v3(in, 1));
              double[] i = D.normalize(D.v3(in, 2));
              double[] h = D.normalize(D.sub(l, i));
              return peakInterval(D.dot(n, h), in[12], D.dot(n, l) > 0);
            });
  }

  /**
   * pow(cosine, shininess) over the cosine's rounding interval: pow's conditioning at huge
   * exponents.
   */
  private static double[] peakInterval(double cosine, double shininess, boolean lit) {
    if (!lit) return null;
    double s = Math.max(shininess, 1e-4);
    return new double[] {
      D.pow(D.clamp(cosine - DOT_ROUNDING, 0, 1), s), D.pow(D.clamp(cosine + DOT_ROUNDING, 0, 1), s)
    };
  }

  private static String peakNote(String what) {
    return "shininess 1, 128, 1e4, 1e6, 1e10, 1e20, 1e30, 3.4e38 (rows); "
        + what
        + " at its peak "
        + "(columns 0-3: random N, N = +Z, |N| = 1 + 1.2e-7, |N| = 1 - 6e-8) or 0.01, 0.03, 0.1, "
        + "0.3 rad off it. Unguarded: pow(max("
        + what
        + ", 0), shininess) after normalize(); "
        + "rounding puts the cosine 1 ulp above 1, and pow of that overflows. pow(c, 1e10) "
        + "turns the cosine's rounding (6e-8) into anything in [0, 1], so the expected value is the "
        + "range over the cosine +- 4 ulps";
  }

  static SweepCase phongPeak() {
    return new SweepCase(
            9,
            "PhongSpecular peak at huge shininess",
            16,
            SHININESS.length,
            4,
            (x, y) -> peakInputs(true, 12, x, y),
            in -> {
              double[] n = D.normalize(D.v3(in, 0));
              double[] l = D.normalize(D.v3(in, 1));
              double[] i = D.normalize(D.v3(in, 2));
              double[] m = D.reflect(D.neg(l), n);
              double hl = D.pow(D.clamp(D.dot(m, D.neg(i)), 0, 1), Math.max(in[12], 1e-4));
              return D.rgb(D.dot(n, l) > 0 ? hl : 0);
            },
            List.of(
                "NormalizeBoundedNormal",
                "NormalizeBoundedDirection",
                "NormalizeNonzeroDirection",
                "PhongSpecular"),
            "",
            """
        vec3 N;
        atom_NormalizeBoundedNormal(in0.xyz, N);
        vec3 L;
        atom_NormalizeBoundedDirection(in1.xyz, L);
        vec3 I;
        atom_NormalizeNonzeroDirection(in2.xyz, I);
        vec3 s;
        atom_PhongSpecular(N, L, I, vec3(1.0), in3.x, s);
        result = vec4(s, 0.0);
        """,
            """
        vec3 N = normalize(in0.xyz);
        vec3 L = normalize(in1.xyz);
        float highlight = pow(max(dot(reflect(-L, N), -normalize(in2.xyz)), 0.0), in3.x);
        result = vec4(dot(N, L) > 0.0 ? highlight : 0.0);
        """,
            1,
            1e-3,
            List.of(),
            peakNote("R.V"))
        .withAlternative(
            in -> {
              double[] n = D.normalize(D.v3(in, 0));
              double[] l = D.normalize(D.v3(in, 1));
              double[] i = D.normalize(D.v3(in, 2));
              double[] m = D.reflect(D.neg(l), n);
              return peakInterval(D.dot(m, D.neg(i)), in[12], D.dot(n, l) > 0);
            });
  }

  static final double[][] ROUGHNESS = {
    {0.5, 0.5}, {0.1, 0.1}, {0.1, 0.01}, {1e-2, 1e-2}, {1e-3, 1e-3}, {1e-4, 1e-4}, {0, 0}, {0, 0.3}
  };
  static final double[] GRAZING = {1, 0.5, 1e-2, 1e-3, 1e-6, 0};

  static SweepCase wardPeak() {
    int w = GRAZING.length * 3;
    String naive =
        """
        float naiveWard(vec3 N, vec3 T, vec3 B, vec3 L, vec3 I, float aT, float aB) {
            vec3 V = -I;
            float nl = dot(N, L);
            float nv = dot(N, V);
            if (nl <= 0.0 || nv <= 0.0) return 0.0;
            vec3 H = normalize(L + V);
            float hT = dot(H, T) / aT;
            float hB = dot(H, B) / aB;
            float hN = dot(H, N);
            return nl * exp(-(hT * hT + hB * hB) / (hN * hN)) / (12.566371 * aT * aB * sqrt(nl * nv));
        }
        """;
    return new SweepCase(
        9,
        "WardSpecular peak at vanishing roughness and grazing angles",
        w,
        ROUGHNESS.length,
        3,
        (x, y) -> {
          Random r = random(13, x, y);
          double cosL = GRAZING[x % GRAZING.length];
          int kind = x / GRAZING.length;
          double phi = 2 * Math.PI * r.nextDouble();
          double sinL = Math.sqrt(1 - cosL * cosL);
          double[] l = D.of(sinL * Math.cos(phi), sinL * Math.sin(phi), cosL);
          // kind 0: mirror (peak), 1: V grazing too, 2: V at 30 deg elsewhere.
          double[] v =
              kind == 0
                  ? D.of(-l[0], -l[1], l[2])
                  : kind == 1
                      ? D.of(-l[1], l[0], l[2])
                      : D.of(0.5 * Math.cos(phi + 2), 0.5 * Math.sin(phi + 2), Math.sqrt(0.75));
          float[] in = new float[16];
          D.put(in, 0, l);
          D.put(in, 1, D.neg(v));
          D.put(in, 2, ROUGHNESS[y]);
          return in;
        },
        in -> {
          double[] n = D.of(0, 0, 1);
          double[] t = D.of(1, 0, 0);
          double[] b = D.of(0, 1, 0);
          double[] l = D.normalize(D.v3(in, 0));
          double[] v = D.neg(D.normalize(D.v3(in, 1)));
          double nl = D.dot(n, l);
          double nv = D.dot(n, v);
          if (!(nl > 0 && nv > 0)) return D.rgb(0);
          double[] h = D.normalize(D.add(l, v));
          double aT = Math.max(in[8], 1e-3);
          double aB = Math.max(in[9], 1e-3);
          double hT = D.dot(h, t) / aT;
          double hB = D.dot(h, b) / aB;
          double hN = D.dot(h, n);
          double lobe = Math.exp(-(hT * hT + hB * hB) / Math.max(hN * hN, 1e-8));
          double ward = lobe / (12.566371 * aT * aB * Math.sqrt(Math.max(nl * nv, 1e-4)));
          return D.rgb(ward * nl);
        },
        List.of("NormalizeBoundedDirection", "NormalizeNonzeroDirection", "WardSpecular"),
        naive,
        """
        vec3 L;
        atom_NormalizeBoundedDirection(in0.xyz, L);
        vec3 I;
        atom_NormalizeNonzeroDirection(in1.xyz, I);
        vec3 s;
        atom_WardSpecular(vec3(0.0, 0.0, 1.0), vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0), L, I,
            vec3(1.0), in2.x, in2.y, s);
        result = vec4(s, 0.0);
        """,
        """
        result = vec4(naiveWard(vec3(0.0, 0.0, 1.0), vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0),
            normalize(in0.xyz), normalize(in1.xyz), in2.x, in2.y));
        """,
        1,
        1e-4,
        List.of(),
        "roughness (aT, aB) = (0.5, 0.5), (0.1, 0.1), (0.1, 0.01), (0.01, 0.01), (1e-3, 1e-3), "
            + "(1e-4, 1e-4), (0, 0), (0, 0.3); N.L = 1, 0.5, 1e-2, 1e-3, 1e-6, 0 with V the mirror "
            + "direction (the peak), V grazing as well, or V at 30 deg. Error relative to max(1, "
            + "|expected|): the peak is 8e4 at roughness 1e-3. Unguarded: Ward's formula without "
            + "the clamps");
  }
}
