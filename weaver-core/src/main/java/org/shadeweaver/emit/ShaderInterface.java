package org.shadeweaver.emit;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.shadeweaver.space.SpaceChoice;

/**
 * What a woven shader reads and writes: its uniforms, samplers, varyings and output, with their
 * semantic types, the nodes that asked for them and, for Vulkan, their bindings, locations and
 * std140 offsets. Enough for an application or the renderer to feed the shader. A record, not JSON:
 * weaver-core has no runtime dependencies, and the CLI writes it as JSON ({@code weave
 * --interface}) through Jackson.
 *
 * @param uniformBlockSize the std140 size of the fragment uniform block in bytes (Vulkan), else 0
 * @param derived the uniforms the host computes from declared ones (space-free paper, 2.3): name to
 *     expression, such as {@code PointWorldToObject(ExtendPoint(lightPos_w))}
 * @param spaceChoice the spaces chosen for space-free nodes and the program's cost, or null
 * @param hostInputs the uniforms the host reads to compute the derived ones, name to semantic type:
 *     the application sets them as it sets any uniform, though the shader may not declare them
 * @param profile the profile's name, such as {@code vulkan}
 * @param stage {@code fragment} or {@code vertex}
 * @param variables every global, in layout order: uniforms, samplers, inputs, outputs, the stage
 *     output
 */
public record ShaderInterface(
    String profile,
    String stage,
    List<ShaderVariable> variables,
    int uniformBlockSize,
    Map<String, String> derived,
    SpaceChoice spaceChoice,
    Map<String, String> hostInputs) {
  /**
   * Copies the variables and the derived uniforms, in their order.
   *
   * @param profile the profile's name
   * @param stage {@code fragment} or {@code vertex}
   * @param variables every global, in layout order
   * @param uniformBlockSize the std140 size of the uniform block, else 0
   * @param derived derived uniform name to its expression
   * @param spaceChoice what space inference chose, or null
   * @param hostInputs the uniforms the derived ones are computed from, name to semantic type
   */
  public ShaderInterface {
    variables = List.copyOf(variables);
    derived = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(derived));
    hostInputs = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(hostInputs));
  }

  /**
   * An interface without derived uniforms or a space choice (a hand-written shader's).
   *
   * @param profile the profile's name
   * @param stage {@code fragment} or {@code vertex}
   * @param variables every global, in layout order
   * @param uniformBlockSize the std140 size of the uniform block, else 0
   */
  public ShaderInterface(
      String profile, String stage, List<ShaderVariable> variables, int uniformBlockSize) {
    this(profile, stage, variables, uniformBlockSize, Map.of(), null, Map.of());
  }

  /**
   * This interface with what space inference chose.
   *
   * @param choice what space inference chose
   * @return a copy with the choice
   */
  public ShaderInterface withSpaceChoice(SpaceChoice choice) {
    return new ShaderInterface(
        profile, stage, variables, uniformBlockSize, derived, choice, hostInputs);
  }

  /**
   * {@return the variables of one role, in layout order}
   *
   * @param role the role wanted
   */
  public List<ShaderVariable> withRole(ShaderVariable.Role role) {
    List<ShaderVariable> out = new ArrayList<>();
    for (ShaderVariable v : variables) if (v.role() == role) out.add(v);
    return out;
  }

  /**
   * {@return the variable of that name, or null}
   *
   * @param name a global's name as the shader declares it
   */
  public ShaderVariable variable(String name) {
    for (ShaderVariable v : variables) if (v.name().equals(name)) return v;
    return null;
  }
}
