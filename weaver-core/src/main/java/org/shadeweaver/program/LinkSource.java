package org.shadeweaver.program;

/** Why an input reads the value it reads. */
public enum LinkSource {
  /** An output of a parent node (through coercions when needed). */
  PARENT,
  /** The param's default global. */
  DEFAULT_GLOBAL,
  /** A uniform the weaver introduced because nothing else fitted. */
  NEW_UNIFORM,
  /** A constant the tree binds the param's default global to ({@code shininess = 64}). */
  CONSTANT
}
