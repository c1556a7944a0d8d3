package org.shadeweaver.emit;

import java.util.List;
import org.shadeweaver.atoms.Stage;

/**
 * GLSL 4.50 for SPIR-V (Vulkan): plain uniforms in one std140 block per stage, samplers at explicit
 * bindings of set 0, every varying at an explicit location.
 */
final class VulkanProfile extends Glsl330Profile {
  VulkanProfile() {
    super("vulkan", "#version 450", List.of("-V", "-S", "frag"));
  }

  @Override
  public boolean usesBlocks() {
    return true;
  }

  @Override
  boolean locatesVaryings() {
    return true;
  }

  @Override
  String uniformsOpen(Stage stage, int binding) {
    return "layout(std140, set = "
        + DESCRIPTOR_SET
        + ", binding = "
        + binding
        + ") uniform "
        + (stage == Stage.VERTEX ? VERTEX_BLOCK : FRAGMENT_BLOCK)
        + " {\n";
  }

  @Override
  String uniformPrefix() {
    return "    ";
  }

  @Override
  String uniformsClose() {
    return "};\n";
  }

  @Override
  String samplerPrefix(int binding) {
    return "layout(set = " + DESCRIPTOR_SET + ", binding = " + binding + ") uniform ";
  }
}
