package org.shadeweaver.rendertests.hardcases;

import java.util.Locale;

/**
 * Error statistics of one half of a sweep against the double-precision reference: the largest
 * absolute error and the largest error in ULP over the finite pixels, and how many pixels have a
 * NaN or infinite channel. The ULP is that of the expected value rounded to float, with 1 as the
 * floor: float ULPs above 1, multiples of 2^-23 (1.19e-7) below (so an error of 1e-7 where 0 is
 * expected counts as about 1, not as 10^38 ULP of FLT_MIN).
 */
final class Stats {
  int pixels;
  int nonFinite;
  double maxAbs;
  double maxUlp;

  /** The largest error relative to max(1, |expected|): what a case's tolerance bounds. */
  double maxScaled;

  int worst = -1;
  int worstNonFinite = -1;

  void add(int index, float[] out, double[] ref, double[] alternative, int channels) {
    if (alternative != null && alternative.length == 2 * channels) {
      // An interval [lo, hi] per channel: the expected value is the point of it nearest the output.
      double[] near = new double[channels];
      for (int c = 0; c < channels; c++) {
        double lo = Math.min(alternative[c], alternative[channels + c]);
        double hi = Math.max(alternative[c], alternative[channels + c]);
        near[c] = Float.isNaN(out[c]) ? ref[c] : Math.max(lo, Math.min(hi, out[c]));
      }
      alternative = near;
    }
    if (alternative != null && error(out, alternative, channels) < error(out, ref, channels)) {
      ref = alternative;
    }
    add(index, out, ref, channels);
  }

  private static double error(float[] out, double[] ref, int channels) {
    double e = 0;
    for (int c = 0; c < channels; c++)
      e = Math.max(e, Math.abs(out[c] - ref[c]) / Math.max(1, Math.abs(ref[c])));
    return Double.isNaN(e) ? Double.POSITIVE_INFINITY : e;
  }

  void add(int index, float[] out, double[] ref, int channels) {
    pixels++;
    boolean finite = true;
    for (int c = 0; c < channels; c++) finite &= Float.isFinite(out[c]);
    if (!finite) {
      if (worstNonFinite < 0) worstNonFinite = index;
      nonFinite++;
      return;
    }
    for (int c = 0; c < channels; c++) {
      double e = Math.abs(out[c] - ref[c]);
      if (Double.isNaN(e)) e = Double.POSITIVE_INFINITY;
      double ulp = e / Math.ulp(Math.max(Math.abs((float) ref[c]), 1f));
      if (worst < 0 || e / Math.max(1, Math.abs(ref[c])) > maxScaled) worst = index;
      maxAbs = Math.max(maxAbs, e);
      maxScaled = Math.max(maxScaled, e / Math.max(1, Math.abs(ref[c])));
      maxUlp = Math.max(maxUlp, ulp);
    }
  }

  static String num(double d) {
    if (d == 0) return "0";
    if (Double.isInfinite(d)) return "inf";
    if (Math.abs(d) >= 1e5 || Math.abs(d) < 1e-3) return String.format(Locale.ROOT, "%.2e", d);
    return String.format(Locale.ROOT, "%.4g", d);
  }

  String ulp() {
    if (pixels == nonFinite) return "-";
    return maxUlp >= 1e6
        ? String.format(Locale.ROOT, "%.1e", maxUlp)
        : String.format(Locale.ROOT, "%.0f", Math.ceil(maxUlp));
  }
}
