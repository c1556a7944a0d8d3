package org.shadeweaver.program;

import java.util.List;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.types.SemanticType;

/**
 * One node of a woven stage, final: a use of an atom from the tree, a coercion the weaver inserted,
 * or the terminal that writes the stage output. It knows its stage, its inputs with the values they
 * read, its outputs, and its body with the node's own names.
 *
 * @param treeId the tree node this came from; null for coercions and the terminal
 * @param coercion the step a coercion node implements; null for other nodes
 * @param scoped true when the body is wrapped in braces (every atom but an {@code @unscoped} one)
 * @param id the node's number in the program, unique, in creation order
 * @param role what put it into the program
 * @param atomName the atom it uses
 * @param stage the stage it runs in
 * @param features the features that hold it, for its comment
 * @param docs its atom's {@code @doc} lines, for its comment
 * @param inputs its linked params, in declaration order
 * @param outputs its returns, in declaration order
 * @param body its atom's body with the node's own names
 */
public record WovenNode(
    int id,
    Role role,
    String atomName,
    String treeId,
    Stage stage,
    List<String> features,
    List<String> docs,
    List<Input> inputs,
    List<Output> outputs,
    String body,
    boolean scoped,
    Coercion coercion) {
  /**
   * Copies the lists and checks that exactly the coercion nodes have a coercion step.
   *
   * @param id the node's number in the program
   * @param role what put it into the program
   * @param atomName the atom it uses
   * @param treeId the tree node it came from, or null
   * @param stage the stage it runs in
   * @param features the features that hold it
   * @param docs its atom's {@code @doc} lines
   * @param inputs its linked params
   * @param outputs its returns
   * @param body its renamed body
   * @param scoped true when the body is wrapped in braces
   * @param coercion the coercion step, for coercion nodes only
   */
  public WovenNode {
    features = List.copyOf(features);
    docs = List.copyOf(docs);
    inputs = List.copyOf(inputs);
    outputs = List.copyOf(outputs);
    if ((role == Role.COERCION) != (coercion != null)) {
      throw new IllegalArgumentException("a coercion node, and only one, has a coercion step");
    }
  }

  /** What put the node into the program. */
  public enum Role {
    /** A use of an atom from the tree. */
    ATOM,
    /** A coercion the weaver inserted to link a value to a param. */
    COERCION,
    /** The terminal that writes the stage output. */
    TERMINAL
  }

  /**
   * One linked param.
   *
   * @param local the identifier that holds it in the body
   * @param type its type in this node (declared, variables bound, or as coerced)
   * @param value the identifier of the value it reads
   * @param valueType that value's type
   * @param producer the id of the node that computes the value, or 0 for a global
   * @param opaque a sampler: linked by name, never assigned
   * @param param the param's name
   * @param source why it reads this value
   */
  public record Input(
      String param,
      String local,
      SemanticType type,
      String value,
      SemanticType valueType,
      int producer,
      LinkSource source,
      boolean opaque) {}

  /**
   * One return.
   *
   * @param writesGlobal true when the body writes the global of that name directly (a vertex
   *     stage's varying), so no local is declared
   * @param port the return's name
   * @param local the identifier that holds it in the body
   * @param type its type, variables bound
   */
  public record Output(String port, String local, SemanticType type, boolean writesGlobal) {}

  /**
   * The coercion a node implements: from and to which type, at what cost.
   *
   * @param from the type it takes
   * @param to the type it makes
   * @param cost its declared cost
   */
  public record Coercion(SemanticType from, SemanticType to, int cost) {}

  /**
   * How often the node runs: per pixel in the fragment stage, per vertex in the vertex stage.
   *
   * @return the frequency
   */
  public Frequency frequency() {
    return stage == Stage.VERTEX ? Frequency.VERTEX : Frequency.PIXEL;
  }

  /**
   * The input of that param, or null.
   *
   * @param param a param's name
   * @return the input
   */
  public Input input(String param) {
    for (Input i : inputs) if (i.param().equals(param)) return i;
    return null;
  }

  /**
   * The output of that port, or null.
   *
   * @param port a return's name
   * @return the output
   */
  public Output output(String port) {
    for (Output o : outputs) if (o.port().equals(port)) return o;
    return null;
  }

  /**
   * A short label for comments and the interface: {@code node 'refl' (Reflect)}.
   *
   * @return the label
   */
  public String label() {
    return switch (role) {
      case ATOM -> "node '" + treeId + "' (" + atomName + ")";
      case COERCION -> "coercion " + atomName + " #" + id;
      case TERMINAL -> "terminal";
    };
  }
}
