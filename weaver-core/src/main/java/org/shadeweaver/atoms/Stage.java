package org.shadeweaver.atoms;

/** The shader stage an atom belongs to. */
public enum Stage {
  /** Runs once per pixel; trees are woven as this stage. */
  FRAGMENT,
  /** Runs once per vertex; the weaver weaves it to feed the fragment stage's varyings. */
  VERTEX
}
