package org.shadeweaver.emit;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.shadeweaver.atoms.GlobalKind;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.program.WovenGlobal;
import org.shadeweaver.program.WovenProgram;
import org.shadeweaver.types.SemanticType;

/**
 * The interface-layout step, before any text: which globals a stage declares and where they live
 * (std140 offsets of the uniform block, descriptor bindings of the block and the samplers,
 * locations of attributes and varyings), as the profile asks. The GLSL writer declares exactly this
 * layout, and the renderer binds by it.
 */
public final class InterfaceLayout {
  private InterfaceLayout() {}

  /**
   * Lays out {@code program}: uniforms, samplers, inputs, outputs and the stage output, in that
   * order. {@code outputLocations} gives a vertex stage's varyings the locations the fragment stage
   * reads them at.
   *
   * @param program the woven stage
   * @param profile the target, which decides bindings and locations
   * @param outputLocations a vertex stage's varying name to location; empty for a fragment stage
   * @return the interface
   */
  public static ShaderInterface of(
      WovenProgram program, Profile profile, Map<String, Integer> outputLocations) {
    boolean vertex = program.stage() == Stage.VERTEX;
    List<ShaderVariable> vars = new ArrayList<>();
    int end = uniforms(program, profile, vertex, vars);
    int binding = Profile.FIRST_SAMPLER_BINDING;
    for (WovenGlobal s : program.reads()) {
      if (s.kind() != GlobalKind.UNIFORM || !s.type().isOpaque()) continue;
      vars.add(
          variable(s, ShaderVariable.Role.SAMPLER, profile.usesBlocks() ? binding++ : -1, -1, -1));
    }
    int location = 0;
    for (WovenGlobal v : program.reads()) {
      if (v.kind() == GlobalKind.UNIFORM) continue;
      boolean attribute = v.kind() == GlobalKind.ATTRIBUTE;
      int at = attribute ? Profile.MESH_ATTRIBUTES.getOrDefault(v.name(), -1) : location;
      boolean located = attribute ? profile.locatesAttributes() : profile.locatesVaryings();
      vars.add(
          variable(
              v,
              attribute ? ShaderVariable.Role.ATTRIBUTE : ShaderVariable.Role.VARYING,
              -1,
              located ? at : -1,
              -1));
      if (!attribute) location += locations(v.type().storage());
    }
    for (WovenGlobal v : program.writes()) {
      int at = outputLocations.getOrDefault(v.name(), -1);
      vars.add(
          variable(v, ShaderVariable.Role.VARYING, -1, profile.locatesVaryings() ? at : -1, -1));
    }
    vars.add(stageOutput(vertex, profile));
    Map<String, String> derived = new java.util.LinkedHashMap<>();
    Map<String, String> hostInputs = new java.util.LinkedHashMap<>();
    for (WovenGlobal g : program.reads()) {
      if (g.derivation() == null) continue;
      derived.put(g.name(), g.derivation().expression());
      g.derivation().inputs().forEach((k, t) -> hostInputs.put(k, t.toString()));
    }
    return new ShaderInterface(
        profile.name(),
        vertex ? "vertex" : "fragment",
        vars,
        end > 0 ? Std140.blockSize(end) : 0,
        derived,
        null,
        hostInputs);
  }

  /** Adds the plain uniforms; returns the end of the std140 block (0 without a block). */
  private static int uniforms(
      WovenProgram program, Profile profile, boolean vertex, List<ShaderVariable> vars) {
    int blockBinding = vertex ? Profile.VERTEX_BLOCK_BINDING : Profile.FRAGMENT_BLOCK_BINDING;
    int end = 0;
    for (WovenGlobal u : program.reads()) {
      if (u.kind() != GlobalKind.UNIFORM || u.type().isOpaque()) continue;
      if (!profile.usesBlocks()) {
        vars.add(variable(u, ShaderVariable.Role.UNIFORM, -1, -1, -1));
        continue;
      }
      String storage = u.type().storage();
      int offset = Std140.place(end, storage);
      vars.add(variable(u, ShaderVariable.Role.UNIFORM, blockBinding, -1, offset));
      end = offset + Std140.size(storage);
    }
    return end;
  }

  private static ShaderVariable stageOutput(boolean vertex, Profile profile) {
    if (vertex) {
      return new ShaderVariable(
          "gl_Position",
          ShaderVariable.Role.OUTPUT,
          "VEC4_C_PNT",
          "vec4",
          List.of("terminal"),
          -1,
          -1,
          -1,
          false);
    }
    String name = profile.colorTarget();
    return new ShaderVariable(
        name,
        ShaderVariable.Role.OUTPUT,
        "VEC4_RGB",
        "vec4",
        List.of("terminal"),
        -1,
        profile.declaresColorOutput() ? 0 : -1,
        -1,
        false);
  }

  private static ShaderVariable variable(
      WovenGlobal g, ShaderVariable.Role role, int binding, int location, int offset) {
    SemanticType t = g.type().withoutVariables();
    return new ShaderVariable(
        g.name(),
        role,
        t.toString(),
        t.storage(),
        g.requestedBy(),
        binding,
        location,
        offset,
        g.introduced());
  }

  /** Locations a varying of this storage type takes. */
  private static int locations(String storage) {
    return switch (storage) {
      case "mat3" -> 3;
      case "mat4" -> 4;
      default -> 1;
    };
  }
}
