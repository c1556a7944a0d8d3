/**
 * The shader weaver's library: weave abstract shade trees of GLSL atoms into shaders. A tool needs
 * the facade ({@link org.shadeweaver.Weaver}, its request and result), the tree builder,
 * diagnostics, the atom library and its types, the profiles and the shader interface, the woven
 * program as records, and what space inference chose; the weaving phases themselves ({@code
 * org.shadeweaver.weave}) are internal.
 */
module org.shadeweaver.core {
  exports org.shadeweaver;
  exports org.shadeweaver.atoms;
  exports org.shadeweaver.emit;
  exports org.shadeweaver.host;
  exports org.shadeweaver.program;
  exports org.shadeweaver.search;
  exports org.shadeweaver.source;
  exports org.shadeweaver.space;
  exports org.shadeweaver.tree;
  exports org.shadeweaver.types;
  exports org.shadeweaver.validate;
}
