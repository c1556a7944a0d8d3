package org.shadeweaver.atoms;

/** The shader stage an atom belongs to. */
public enum Stage {
  FRAGMENT,
  VERTEX
}
