package org.shadeweaver.program;

/**
 * How often a value is computed (space-free paper, section 2.3): once per model (uniforms), per
 * vertex (varyings), or per pixel (everything the fragment stage computes).
 */
public enum Frequency {
  MODEL,
  VERTEX,
  PIXEL
}
