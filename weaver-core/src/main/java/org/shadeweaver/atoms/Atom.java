package org.shadeweaver.atoms;

import java.util.List;
import java.util.Set;
import org.shadeweaver.source.CommentText;
import org.shadeweaver.source.Position;

/**
 * A GLSL snippet with a typed interface. A coercion atom ({@code cost >= 0}) is a typing rule run
 * backwards: one param, one return, a cost, and the axes it {@code @resets}.
 *
 * @param docs the {@code @doc} lines, each kept as {@link CommentText#escape} makes it: they are
 *     written into comments of woven shaders
 * @param body the text between the declaration lines, byte for byte
 * @param cost the coercion cost, or -1 for an ordinary atom
 * @param operation how the body behaves under a change of space ({@code @operation}; metric when an
 *     atom with basis variables does not say, the safe choice)
 * @param identifiers every variable-position identifier of the body, computed from it (pass null):
 *     weaving asks for them per node, and bodies are shared by many nodes
 * @param name the atom's name, as trees name it; {@code Name@variant} for a variant
 * @param stage the stage the atom's code runs in
 * @param params the inputs, in declaration order
 * @param returns the outputs, in declaration order
 * @param globals the uniforms, varyings and attributes the body reads
 * @param routines the routines the body calls, emitted once before {@code main}
 * @param structs the structs the body uses
 * @param resets for a coercion, the axes it resets to a wildcard (a normalization's length)
 * @param multiAspect whether the atom is meant to be shared by several features
 *     ({@code @multi-aspect}); documentation only
 * @param unscoped whether the body is woven without the braces that scope its locals
 *     ({@code @unscoped})
 * @param position where the atom's {@code !!! START} line is
 */
public record Atom(
    String name,
    Stage stage,
    List<Port> params,
    List<Port> returns,
    List<Global> globals,
    List<String> routines,
    List<String> structs,
    int cost,
    Set<String> resets,
    boolean multiAspect,
    boolean unscoped,
    List<String> docs,
    Operation operation,
    String body,
    Position position,
    Set<String> identifiers) {
  /**
   * Copies the collections and escapes the docs for comments; computes {@code identifiers} from the
   * body.
   *
   * @param name the atom's name
   * @param stage the stage the atom's code runs in
   * @param params the inputs
   * @param returns the outputs
   * @param globals the globals the body reads
   * @param routines the routines the body calls
   * @param structs the structs the body uses
   * @param cost the coercion cost, or -1 for an ordinary atom
   * @param resets the axes a coercion resets
   * @param multiAspect whether it is meant to be shared by several features
   * @param unscoped whether the body is woven without braces
   * @param docs the {@code @doc} lines
   * @param operation how the body behaves under a change of space
   * @param body the code
   * @param position where the atom is declared
   * @param identifiers ignored: computed from the body
   */
  public Atom {
    params = List.copyOf(params);
    returns = List.copyOf(returns);
    globals = List.copyOf(globals);
    routines = List.copyOf(routines);
    structs = List.copyOf(structs);
    resets = Set.copyOf(resets);
    docs = docs.stream().map(CommentText::escape).toList();
    if (operation == null) throw new IllegalArgumentException("an atom has an operation class");
    identifiers = java.util.Collections.unmodifiableSet(Identifiers.in(body));
  }

  /**
   * The identifiers of the body that are not its ports: locals, globals, calls.
   *
   * @return the body's own names
   */
  public Set<String> bodyLocals() {
    Set<String> out = new java.util.HashSet<>(identifiers);
    for (Port p : params) out.remove(p.name());
    for (Port p : returns) out.remove(p.name());
    return out;
  }

  /**
   * {@return whether this is a coercion atom (a cost of 0 or more), which the search inserts and
   * trees never name}
   */
  public boolean isCoercion() {
    return cost >= 0;
  }

  /**
   * {@return the param of that name, or null}
   *
   * @param name a param's name
   */
  public Port param(String name) {
    for (Port p : params) if (p.name().equals(name)) return p;
    return null;
  }

  /**
   * {@return the return of that name, or null}
   *
   * @param name a return's name
   */
  public Port output(String name) {
    for (Port p : returns) if (p.name().equals(name)) return p;
    return null;
  }

  /**
   * {@return the global of that name, or null}
   *
   * @param name a global's name
   */
  public Global global(String name) {
    for (Global g : globals) if (g.name().equals(name)) return g;
    return null;
  }
}
