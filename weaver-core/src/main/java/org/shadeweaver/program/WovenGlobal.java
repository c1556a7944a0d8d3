package org.shadeweaver.program;

import java.util.List;
import java.util.Map;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.GlobalKind;
import org.shadeweaver.types.SemanticType;

/**
 * A global a woven stage reads (a uniform, sampler, varying or mesh attribute) or writes (a vertex
 * stage's varying), final.
 *
 * @param global its declaration (for a written varying, the vertex atom's return as a varying)
 * @param type the type the stage reads it at (a varying after interpolation) or writes it with
 * @param introduced true for a uniform the weaver made up because nothing fed an input
 * @param requestedBy the nodes that link it or read it in their bodies, as node labels
 * @param baseName the declared global this is an instance of (a space-free varying such as {@code
 *     surfaceNormal}, instantiated as {@code surfaceNormal_e}); its own name otherwise
 * @param bindings the codes the declared global's type variables took in this instance
 * @param derivation how the host computes a derived uniform from a declared one, or null
 */
public record WovenGlobal(
    Global global,
    SemanticType type,
    boolean introduced,
    List<String> requestedBy,
    String baseName,
    Map<String, String> bindings,
    Derivation derivation) {
  /**
   * Copies the requesting nodes and the bindings.
   *
   * @param global its declaration
   * @param type the type the stage reads or writes it at
   * @param introduced true for a uniform the weaver made up
   * @param requestedBy the nodes that link or read it
   * @param baseName the declared global this is an instance of
   * @param bindings the codes its type variables took
   * @param derivation how the host computes it, or null
   */
  public WovenGlobal {
    requestedBy = List.copyOf(requestedBy);
    bindings = Map.copyOf(bindings);
  }

  /**
   * A uniform computed once per model on the host (space-free paper, section 2.3): the declared
   * uniform it comes from and the coercions applied to it in order, or a GLSL expression over
   * declared uniforms that an atom body computed (then {@code coercions} is empty), and what it
   * costs.
   *
   * @param source the declared uniform it is computed from, or the expression
   * @param coercions the coercion atoms applied, in order
   * @param cost their total declared cost, paid once per model
   * @param inputs the declared uniforms it reads, with their types
   */
  public record Derivation(
      String source, List<String> coercions, int cost, Map<String, SemanticType> inputs) {
    /**
     * Copies the coercions and the inputs.
     *
     * @param source the declared uniform it is computed from, or the expression
     * @param coercions the coercion atoms applied, in order
     * @param cost their total declared cost, paid once per model
     * @param inputs the declared uniforms it reads, with their types
     */
    public Derivation {
      coercions = List.copyOf(coercions);
      inputs = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(inputs));
    }

    /**
     * The derivation as an expression, innermost first: {@code PointWorldToObject(...)}.
     *
     * @return the expression
     */
    public String expression() {
      String e = source;
      for (String c : coercions) e = c + "(" + e + ")";
      return e;
    }
  }

  /**
   * A global read or written as it was declared.
   *
   * @param global the declaration
   * @param type the type the stage reads it at
   * @param introduced true for a uniform the weaver made up
   * @param requestedBy the nodes that link or read it
   * @return the global, its own base name, no bindings or derivation
   */
  public static WovenGlobal of(
      Global global, SemanticType type, boolean introduced, List<String> requestedBy) {
    return new WovenGlobal(global, type, introduced, requestedBy, global.name(), Map.of(), null);
  }

  /** {@return the name the shader declares it by, which atoms share} */
  public String name() {
    return global.name();
  }

  /** {@return whether it is a uniform, a varying or an attribute} */
  public GlobalKind kind() {
    return global.kind();
  }

  /** {@return what it means, written into the shader's comments and its interface} */
  public String doc() {
    return global.doc();
  }

  /**
   * How often the value changes: per model for uniforms, per vertex for the others.
   *
   * @return the frequency
   */
  public Frequency frequency() {
    return kind() == GlobalKind.UNIFORM ? Frequency.MODEL : Frequency.VERTEX;
  }
}
