package org.shadeweaver.emit;

import java.util.List;
import java.util.Map;

/** GLSL 1.10, the AST paper's dialect: {@code attribute}, {@code varying}, {@code gl_FragColor}. */
final class Glsl110Profile extends Profile {
  Glsl110Profile() {
    super("glsl110", "#version 110", Map.of(), List.of("-S", "frag"));
  }

  @Override
  boolean locatesAttributes() {
    return false;
  }

  @Override
  boolean locatesVaryings() {
    return false;
  }

  @Override
  public String colorTarget() {
    return "gl_FragColor";
  }

  @Override
  boolean declaresColorOutput() {
    return false;
  }

  @Override
  String inputPrefix(boolean attribute, int location, boolean flat) {
    return attribute ? "attribute " : "varying ";
  }

  @Override
  String outputPrefix(int location, boolean flat) {
    return "varying ";
  }
}
