package org.shadeweaver.emit;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.shadeweaver.space.Cost;
import org.shadeweaver.space.SpaceChoice;

/**
 * What a woven shader reads and writes: its uniforms, samplers, varyings and output, with their
 * semantic types, the nodes that asked for them and, for Vulkan, their bindings, locations and
 * std140 offsets. Enough for an application or the renderer to feed the shader.
 *
 * @param uniformBlockSize the std140 size of the fragment uniform block in bytes (Vulkan), else 0
 * @param derived the uniforms the host computes from declared ones (space-free paper, 2.3): name to
 *     expression, such as {@code PointWorldToObject(ExtendPoint(lightPos_w))}
 * @param spaceChoice the spaces chosen for space-free nodes and the program's cost, or null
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
    SpaceChoice spaceChoice) {
  /**
   * Copies the variables and the derived uniforms, in their order.
   *
   * @param profile the profile's name
   * @param stage {@code fragment} or {@code vertex}
   * @param variables every global, in layout order
   * @param uniformBlockSize the std140 size of the uniform block, else 0
   * @param derived derived uniform name to its expression
   * @param spaceChoice what space inference chose, or null
   */
  public ShaderInterface {
    variables = List.copyOf(variables);
    derived = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(derived));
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
    this(profile, stage, variables, uniformBlockSize, Map.of(), null);
  }

  /**
   * This interface with what space inference chose.
   *
   * @param choice what space inference chose
   * @return a copy with the choice
   */
  public ShaderInterface withSpaceChoice(SpaceChoice choice) {
    return new ShaderInterface(profile, stage, variables, uniformBlockSize, derived, choice);
  }

  /** {@code "derived"}: each derived uniform's expression over the declared uniforms. */
  private void derivedJson(StringBuilder out) {
    out.append(",\n  \"derived\": {");
    int i = 0;
    for (var e : derived.entrySet()) {
      out.append(i++ == 0 ? "" : ", ")
          .append(quote(e.getKey()))
          .append(": ")
          .append(quote(e.getValue()));
    }
    out.append('}');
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

  /**
   * The interface as JSON, keys in a fixed order, for tools and the renderer.
   *
   * @return the JSON text
   */
  public String toJson() {
    StringBuilder out = new StringBuilder("{\n");
    out.append("  \"profile\": ").append(quote(profile)).append(",\n");
    out.append("  \"stage\": ").append(quote(stage)).append(",\n");
    out.append("  \"uniformBlockSize\": ").append(uniformBlockSize).append(",\n");
    out.append("  \"variables\": [");
    for (int i = 0; i < variables.size(); i++) {
      ShaderVariable v = variables.get(i);
      out.append(i == 0 ? "\n" : ",\n").append("    {");
      out.append("\"name\": ").append(quote(v.name()));
      out.append(", \"role\": ").append(quote(v.role().label()));
      out.append(", \"semanticType\": ").append(quote(v.semanticType()));
      out.append(", \"glslType\": ").append(quote(v.glslType()));
      out.append(", \"binding\": ").append(v.binding());
      out.append(", \"location\": ").append(v.location());
      out.append(", \"offset\": ").append(v.offset());
      out.append(", \"introduced\": ").append(v.introduced());
      out.append(", \"requestedBy\": [");
      for (int j = 0; j < v.requestedBy().size(); j++) {
        out.append(j == 0 ? "" : ", ").append(quote(v.requestedBy().get(j)));
      }
      out.append("]}");
    }
    out.append(variables.isEmpty() ? "]" : "\n  ]");
    if (!derived.isEmpty()) derivedJson(out);
    if (spaceChoice != null) spaceJson(out);
    out.append("\n}\n");
    return out.toString();
  }

  /** {@code "spaces"} (node id to basis code) and {@code "cost"}, with the runner-up's. */
  private void spaceJson(StringBuilder out) {
    out.append(",\n  \"spaces\": {");
    int i = 0;
    for (var e : new java.util.TreeMap<>(spaceChoice.spaces()).entrySet()) {
      out.append(i++ == 0 ? "" : ", ")
          .append(quote(e.getKey()))
          .append(": ")
          .append(quote(e.getValue()));
    }
    out.append("},\n  \"cost\": ").append(costJson(spaceChoice.cost()));
    if (spaceChoice.runnerUpCost() != null) {
      out.append(",\n  \"runnerUpCost\": ").append(costJson(spaceChoice.runnerUpCost()));
    }
    out.append(",\n  \"unitaryAssumptions\": [");
    i = 0;
    for (String a : new java.util.TreeSet<>(spaceChoice.assumptions())) {
      out.append(i++ == 0 ? "" : ", ").append(quote(a));
    }
    out.append("]");
  }

  private static String costJson(Cost c) {
    return "{\"pixel\": "
        + c.pixel()
        + ", \"vertex\": "
        + c.vertex()
        + ", \"model\": "
        + c.model()
        + "}";
  }

  static String quote(String s) {
    StringBuilder out = new StringBuilder("\"");
    for (int i = 0; i < s.length(); i++) {
      char c = s.charAt(i);
      switch (c) {
        case '"' -> out.append("\\\"");
        case '\\' -> out.append("\\\\");
        case '\n' -> out.append("\\n");
        case '\t' -> out.append("\\t");
        default -> {
          if (c < 0x20) {
            out.append(String.format("\\u%04x", (int) c));
          } else {
            out.append(c);
          }
        }
      }
    }
    return out.append('"').toString();
  }
}
