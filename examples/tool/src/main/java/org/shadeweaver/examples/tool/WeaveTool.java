package org.shadeweaver.examples.tool;

import com.fasterxml.jackson.databind.ObjectMapper;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.tree.ShadeTree;

/**
 * A tool that uses the weaver as a library: it builds the AST paper's bumpy glass tree (Figures
 * 1 and 4) in code, weaves it against the standard atoms, and prints the fragment shader and its
 * interface as JSON (through Jackson). {@code WeaveTool [glsl110|glsl330|vulkan]}, vulkan by default.
 */
public final class WeaveTool {
  private WeaveTool() {}

  public static void main(String[] args) throws Exception {
    Profile profile = Profile.named(args.length > 0 ? args[0] : "vulkan");
    if (profile == null) {
      System.err.println("usage: WeaveTool [glsl110|glsl330|vulkan]");
      System.exit(2);
    }
    ShadeTree glass = ShadeTree.builder("Bumpy glass")
        .node("parallax", "ParallaxHeight")
        .node("normals", "NormalMap")
        .node("refl", "Reflect")
        .node("envRefl", "CubeMap")
        .node("fresnel", "Fresnel")
        .node("modRefl", "Modulate")
        .node("refr", "Refract")
        .node("envRefr", "CubeMap")
        .node("invert", "1-x")
        .node("modRefr", "Modulate")
        .node("sum", "+")
        .arrow("parallax", "normals", "refl", "envRefl", "modRefl", "sum")
        .arrow("normals", "refr", "envRefr", "modRefr", "sum")
        .arrow("normals", "fresnel", "modRefl")
        .arrow("fresnel", "invert", "modRefr")
        .feature("Parallax mapping", "parallax", "normals")
        .feature("Reflection", "refl", "envRefl", "fresnel", "modRefl")
        .feature("Refraction", "refr", "envRefr", "fresnel", "invert", "modRefr")
        .build();

    AtomLibrary.Loaded atoms = AtomLibrary.standard();
    WeaveResult result = new Weaver(atoms.library()).weave(WeaveRequest.of(glass).withProfile(profile));
    for (Diagnostic d : result.diagnostics()) System.err.println(d.format());
    if (!result.succeeded()) System.exit(1);
    System.out.print(result.glsl());
    System.out.println();
    // The interface is a record (ShaderInterface); Jackson writes records as JSON objects.
    System.out.println(
        new ObjectMapper().writerWithDefaultPrettyPrinter().writeValueAsString(result.shaderInterface()));
  }
}
