package org.shadeweaver.emit;

import java.util.List;
import java.util.Map;
import org.shadeweaver.atoms.Stage;

/** GLSL 1.10, the AST paper's dialect: {@code attribute}, {@code varying}, {@code gl_FragColor}. */
final class Glsl110Profile extends Profile {
  Glsl110Profile() {
    super("glsl110", "#version 110", Map.of(), List.of("-S", "frag"));
  }

  @Override
  public boolean usesBlocks() {
    return false;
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
  String uniformsOpen(Stage stage, int binding) {
    return "";
  }

  @Override
  String uniformPrefix() {
    return "uniform ";
  }

  @Override
  String uniformsClose() {
    return "";
  }

  @Override
  String samplerPrefix(int binding) {
    return "uniform ";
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
