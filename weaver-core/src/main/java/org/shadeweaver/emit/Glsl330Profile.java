package org.shadeweaver.emit;

import java.util.List;

/**
 * GLSL 3.30 core: {@code in}/{@code out}, a declared color output, attributes at their mesh
 * locations, the renamed texture built-ins. Vulkan's GLSL 4.50 extends it.
 */
sealed class Glsl330Profile extends Profile permits VulkanProfile {
  Glsl330Profile() {
    this("glsl330", "#version 330 core", List.of("-S", "frag"));
  }

  Glsl330Profile(String name, String versionLine, List<String> validatorArguments) {
    super(name, versionLine, renamedBuiltins(), validatorArguments);
  }

  @Override
  boolean locatesAttributes() {
    return true;
  }

  @Override
  boolean locatesVaryings() {
    return false;
  }

  @Override
  public String colorTarget() {
    return OUTPUT_NAME;
  }

  @Override
  boolean declaresColorOutput() {
    return true;
  }

  @Override
  String inputPrefix(boolean attribute, int location, boolean flat) {
    // Integer varyings cannot be interpolated; attributes take no qualifier.
    return located(location) + (flat && !attribute ? "flat " : "") + "in ";
  }

  @Override
  String outputPrefix(int location, boolean flat) {
    return located(location) + (flat ? "flat " : "") + "out ";
  }

  private static String located(int location) {
    return location >= 0 ? "layout(location = " + location + ") " : "";
  }
}
