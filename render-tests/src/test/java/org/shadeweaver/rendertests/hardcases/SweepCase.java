package org.shadeweaver.rendertests.hardcases;

import java.util.List;
import org.shadeweaver.render.Texture;

/**
 * One full-screen sweep: a grid of inputs (up to four vec4s a pixel, {@code in0}..{@code in3} in
 * the shader), the GLSL statements that compute {@code vec4 result} from them with the library's
 * atoms (guarded) and with the naive formula (unguarded), and the double-precision reference of the
 * library's formula at the same float inputs.
 *
 * @param group the group number (1-10)
 * @param name a short title
 * @param atoms the library atoms whose bodies the shader wraps as functions ({@code atom_NAME})
 * @param naive extra GLSL functions for the unguarded code (may be empty)
 * @param guarded statements that set {@code result} with the library's code
 * @param unguarded statements that set {@code result} with the naive code
 * @param channels how many channels of {@code result} are compared (1-4)
 * @param tolerance the largest absolute error the guarded code may have
 * @param note what the inputs are and what the guard does, for the report
 * @param alternative see {@link #withAlternative}; null for none
 */
record SweepCase(
    int group,
    String name,
    int width,
    int height,
    int inputVectors,
    Inputs inputs,
    Reference reference,
    List<String> atoms,
    String naive,
    String guarded,
    String unguarded,
    int channels,
    double tolerance,
    List<Sampler> samplers,
    String note,
    Reference alternative) {

  SweepCase(
      int group,
      String name,
      int width,
      int height,
      int inputVectors,
      Inputs inputs,
      Reference reference,
      List<String> atoms,
      String naive,
      String guarded,
      String unguarded,
      int channels,
      double tolerance,
      List<Sampler> samplers,
      String note) {
    this(
        group,
        name,
        width,
        height,
        inputVectors,
        inputs,
        reference,
        atoms,
        naive,
        guarded,
        unguarded,
        channels,
        tolerance,
        samplers,
        note,
        null);
  }

  /**
   * The same case where an ill-conditioned input (a branch decided by a quantity within rounding of
   * its threshold) may take either branch: {@code alternative} gives the other branch's result, or
   * null where the input is well conditioned; a pixel's error is the smaller of the two. An
   * alternative of 2 * channels values is an interval instead, lows then highs: the range the
   * result spans when an ill-conditioned intermediate moves by its rounding error.
   */
  SweepCase withAlternative(Reference other) {
    return new SweepCase(
        group,
        name,
        width,
        height,
        inputVectors,
        inputs,
        reference,
        atoms,
        naive,
        guarded,
        unguarded,
        channels,
        tolerance,
        samplers,
        note,
        other);
  }

  /**
   * The same case with a sentence for the report saying which normalization the weaver chooses for
   * the chain's inputs, and why (what their types prove).
   */
  SweepCase normalization(String why) {
    return new SweepCase(
        group,
        name,
        width,
        height,
        inputVectors,
        inputs,
        reference,
        atoms,
        naive,
        guarded,
        unguarded,
        channels,
        tolerance,
        samplers,
        note + ". Normalization: " + why,
        alternative);
  }

  /** The inputs of pixel (x, y) of the input grid: up to 16 floats. */
  interface Inputs {
    float[] at(int x, int y);
  }

  /** The expected result (channels values) from the pixel's 16 input floats, in double. */
  interface Reference {
    double[] of(float[] in);
  }

  /** A texture an atom samples (a global of the atom, passed to its function). */
  record Sampler(String name, int binding, Texture texture) {}

  String id() {
    return group
        + "-"
        + name.toLowerCase(java.util.Locale.ROOT)
            .replaceAll("[^a-z0-9]+", "-")
            .replaceAll("(^-|-$)", "");
  }
}
