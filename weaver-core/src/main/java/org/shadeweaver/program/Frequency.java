package org.shadeweaver.program;

/**
 * How often a value is computed (space-free paper, section 2.3): once per model (uniforms), per
 * vertex (varyings), or per pixel (everything the fragment stage computes).
 */
public enum Frequency {
  /** Once per model, on the host: uniforms and derived uniforms. */
  MODEL,
  /** Once per vertex: the vertex stage and its varyings. */
  VERTEX,
  /** Once per pixel: the fragment stage. */
  PIXEL
}
