package org.shadeweaver.atoms;

import java.util.List;
import java.util.Set;
import org.shadeweaver.source.CommentText;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.SourceLine;

/**
 * A GLSL snippet with a typed interface. A coercion atom ({@code cost >= 0}) is a typing rule run
 * backwards: one param, one return, a cost, and the axes it {@code @resets}.
 *
 * @param docs the {@code @doc} lines, each kept as {@link CommentText#escape} makes it: they are
 *     written into comments of woven shaders
 * @param body the text between the declaration lines, byte for byte
 * @param bodySource where each line of {@code body} is in the atom file, one entry a line
 *     (declaration lines may come between them); empty for an atom the weaver makes itself
 * @param cost the coercion cost, or -1 for an ordinary atom
 * @param operation how the body behaves under a change of space ({@code @operation}; metric when an
 *     atom with basis variables does not say, the safe choice)
 * @param identifiers every variable-position identifier of the body, computed from it (pass null):
 *     weaving asks for them per node, and bodies are shared by many nodes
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
    List<SourceLine> bodySource,
    Position position,
    Set<String> identifiers) {
  public Atom {
    params = List.copyOf(params);
    returns = List.copyOf(returns);
    globals = List.copyOf(globals);
    routines = List.copyOf(routines);
    structs = List.copyOf(structs);
    resets = Set.copyOf(resets);
    bodySource = List.copyOf(bodySource);
    docs = docs.stream().map(CommentText::escape).toList();
    if (operation == null) throw new IllegalArgumentException("an atom has an operation class");
    identifiers = java.util.Collections.unmodifiableSet(Identifiers.in(body));
  }

  /** An atom the weaver makes itself: its body comes from no file. */
  public Atom(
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
    this(
        name,
        stage,
        params,
        returns,
        globals,
        routines,
        structs,
        cost,
        resets,
        multiAspect,
        unscoped,
        docs,
        operation,
        body,
        List.of(),
        position,
        identifiers);
  }

  /** The identifiers of the body that are not its ports: locals, globals, calls. */
  public Set<String> bodyLocals() {
    Set<String> out = new java.util.HashSet<>(identifiers);
    for (Port p : params) out.remove(p.name());
    for (Port p : returns) out.remove(p.name());
    return out;
  }

  public boolean isCoercion() {
    return cost >= 0;
  }

  public Port param(String name) {
    for (Port p : params) if (p.name().equals(name)) return p;
    return null;
  }

  public Port output(String name) {
    for (Port p : returns) if (p.name().equals(name)) return p;
    return null;
  }

  public Global global(String name) {
    for (Global g : globals) if (g.name().equals(name)) return g;
    return null;
  }
}
