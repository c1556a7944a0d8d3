package org.shadeweaver.render;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The schema of one {@code key=value} parameter of a scene statement: the component counts it
 * accepts, its default, its lower bound and whether it is a whole number. Statements, mesh kinds
 * ({@link MeshKind}) and texture kinds ({@link TextureKind}) list theirs; {@link SceneParser}
 * checks values against them.
 */
record SceneParameter(String name, int[] arities, double[] fallback, double min, boolean integer) {
  /** Largest value of a count parameter (segments, texture sizes, image sizes). */
  static final int MAX_COUNT = 4096;

  /** Three numbers, any value. */
  static SceneParameter vector(String name, double... fallback) {
    return new SceneParameter(name, new int[] {3}, fallback, Double.NEGATIVE_INFINITY, false);
  }

  /** One number, any value. */
  static SceneParameter number(String name, double fallback) {
    return new SceneParameter(
        name, new int[] {1}, new double[] {fallback}, Double.NEGATIVE_INFINITY, false);
  }

  /** One number above zero. */
  static SceneParameter positive(String name, double fallback) {
    return new SceneParameter(name, new int[] {1}, new double[] {fallback}, 0, false);
  }

  /** A whole number from {@code min} to {@link #MAX_COUNT}. */
  static SceneParameter count(String name, int fallback, int min) {
    return new SceneParameter(name, new int[] {1}, new double[] {fallback}, min, true);
  }

  /** A whole number of either sign, at most 1e9 in magnitude (a random seed). */
  static SceneParameter whole(String name, int fallback) {
    return new SceneParameter(name, new int[] {1}, new double[] {fallback}, -1e9, true);
  }

  /** The parameters by name, in the order given (the order error messages list them in). */
  static Map<String, SceneParameter> schema(SceneParameter... list) {
    Map<String, SceneParameter> out = new LinkedHashMap<>();
    for (SceneParameter p : list) out.put(p.name(), p);
    return out;
  }

  /**
   * What is wrong with {@code v} (given as {@code text}) for this parameter, or null when it fits:
   * the wrong component count, a fraction or out-of-range count, a value below the bound.
   */
  String problem(double[] v, String text) {
    boolean arityOk = false;
    for (int a : arities) arityOk |= a == v.length;
    if (!arityOk) {
      String expected =
          arities.length == 1 ? Integer.toString(arities[0]) : arities[0] + " or " + arities[1];
      return "'"
          + name
          + "' takes "
          + expected
          + (expected.equals("1") ? " number" : " numbers")
          + ", not "
          + v.length;
    }
    for (double d : v) {
      if (integer && (d != Math.rint(d) || Math.abs(d) > (min > -1 ? MAX_COUNT : 1e9))) {
        return "'"
            + name
            + "' must be a whole number"
            + (min > -1 ? " from " + format(min) + " to " + MAX_COUNT : "")
            + ", not "
            + text;
      }
      if (d < min || (min == 0 && d == 0 && !integer)) {
        return "'"
            + name
            + "' must be "
            + (integer ? "at least " + format(min) : "positive")
            + ", not "
            + text;
      }
      // A positive size that float rounds to zero (or to a denormal, which GPUs may flush to
      // zero) makes the same degenerate geometry as zero.
      if (min == 0 && !integer && (float) d < Float.MIN_NORMAL) {
        return "'"
            + name
            + "' must be at least "
            + Float.MIN_NORMAL
            + " (the smallest normal float), not "
            + text;
      }
    }
    return null;
  }

  /** {@code name=default}, as the scene-file reference writes it: {@code a=1,1,1}. */
  String synopsis() {
    StringBuilder out = new StringBuilder(name).append('=');
    for (int i = 0; i < fallback.length; i++) {
      out.append(i == 0 ? "" : ",").append(format(fallback[i]));
    }
    return out.toString();
  }

  static String format(double d) {
    return d == Math.rint(d) && Math.abs(d) < 1e9 ? Long.toString((long) d) : Double.toString(d);
  }
}
