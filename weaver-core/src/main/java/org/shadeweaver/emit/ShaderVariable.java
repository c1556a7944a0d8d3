package org.shadeweaver.emit;

import java.util.List;

/**
 * One global of a woven shader, as a tool or renderer binds it.
 *
 * @param role uniform, sampler, varying, attribute (mesh input of a vertex stage) or output
 * @param semanticType canonical semantic type, such as {@code VEC3_W_VEC}
 * @param glslType storage type, such as {@code vec3}
 * @param requestedBy the nodes that read it, as {@code node 'refl' (Reflect)}
 * @param binding descriptor binding (Vulkan samplers and the uniform block), else -1
 * @param location input or output location (Vulkan and GLSL 3.30 outputs), else -1
 * @param offset std140 byte offset inside the uniform block (Vulkan uniforms), else -1
 * @param introduced true when the weaver made it up because nothing fed an input
 * @param name the name the shader declares it by
 */
public record ShaderVariable(
    String name,
    Role role,
    String semanticType,
    String glslType,
    List<String> requestedBy,
    int binding,
    int location,
    int offset,
    boolean introduced) {
  /**
   * Copies the requesting nodes.
   *
   * @param name the name the shader declares it by
   * @param role what kind of global it is
   * @param semanticType canonical semantic type
   * @param glslType storage type
   * @param requestedBy the nodes that read it
   * @param binding descriptor binding, else -1
   * @param location input or output location, else -1
   * @param offset std140 byte offset, else -1
   * @param introduced true when the weaver made it up
   */
  public ShaderVariable {
    requestedBy = List.copyOf(requestedBy);
  }

  /** What kind of global it is. */
  public enum Role {
    /** A plain uniform: a value the application sets, in the uniform block for Vulkan. */
    UNIFORM("uniform"),
    /** A texture sampler, bound by the application. */
    SAMPLER("sampler"),
    /**
     * A value interpolated from the vertex stage: a fragment stage's input, a vertex stage's
     * output.
     */
    VARYING("varying"),
    /** A mesh input of a vertex stage. */
    ATTRIBUTE("attribute"),
    /** The stage output: the pixel color or the clip-space position. */
    OUTPUT("output");

    private final String label;

    Role(String label) {
      this.label = label;
    }

    /** {@return the word the interface's JSON uses for the role} */
    public String label() {
      return label;
    }
  }
}
