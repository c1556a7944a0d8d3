package org.shadeweaver.weave;

import java.util.ArrayList;
import java.util.List;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.GlobalKind;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.search.CoercionSearch;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeNode;

/**
 * Weaves the vertex stage a fragment program needs: for each varying the fragment stage reads,
 * the vertex-stage atom that returns it, plus {@code VertexPosition} for {@code gl_Position}.
 * The same matching links their inputs to mesh attributes and uniforms (their defaults, coerced),
 * so a world-space position computed for one varying serves all. Only what is read is computed.
 */
public final class VertexStage {
  /** The vertex atom whose return feeds gl_Position. */
  public static final String POSITION_ATOM = "VertexPosition";

  private VertexStage() {}

  public static WovenProgram weave(WovenProgram fragment, AtomLibrary library, CoercionSearch search,
      NameAllocator names, Atom terminal, List<String> variants, Diagnostics diagnostics) {
    List<ProgramNode> nodes = new ArrayList<>();
    Position here = Position.synthetic("vertex stage");
    for (Value v : fragment.globals()) {
      if (v.global().kind() != GlobalKind.VARYING) continue;
      Atom provider = provider(library, v.name(), variants);
      if (provider == null) {
        diagnostics.error(DiagnosticCode.WEAVE_NO_PROVIDER, v.global().position(), "no vertex-stage"
            + " atom returns varying '" + v.name() + "' (" + v.type() + "); add one with"
            + " '@stage vertex' and '@return " + v.name() + ":" + v.global().type() + "'");
        continue;
      }
      nodes.add(ProgramNode.forAtom(nodes.size() + 1, provider, new TreeNode(v.name(), provider.name(), here),
          List.of()));
    }
    Atom position = library.atom(POSITION_ATOM);
    if (position == null || position.stage() != Stage.VERTEX) {
      diagnostics.error(DiagnosticCode.WEAVE_NO_PROVIDER, here, "no vertex-stage atom '" + POSITION_ATOM
          + "' gives the clip-space position");
      return null;
    }
    if (diagnostics.hasErrors()) return null;
    nodes.add(ProgramNode.forAtom(nodes.size() + 1, position, new TreeNode("position", POSITION_ATOM, here),
        List.of()));
    nodes.add(ProgramNode.terminal(nodes.size() + 1, terminal));

    Renamer.rename(nodes.subList(0, nodes.size() - 1), library, names);
    for (ProgramNode n : nodes.subList(0, nodes.size() - 2)) {
      n.writeGlobal(n.treeNode().id(), n.treeNode().id());
    }
    ShadeTree none = new ShadeTree(fragment.shaderName(), fragment.treePath(), List.of(), List.of(),
        List.of(), null);
    var readType = Value.readType(Stage.VERTEX, library.types(), true, org.shadeweaver.atoms.Global::type);
    InputMatcher matcher = new InputMatcher(library, search, names, readType, diagnostics);
    InputMatcher.Matched matched = matcher.match(none, nodes, nodes.size() + 1);
    if (diagnostics.hasErrors()) return null;
    WovenProgram program = ProgramAssembler.assemble(fragment.shaderName(), fragment.treePath(),
        Stage.VERTEX, nodes, matched, library, readType);
    for (Value g : program.globals()) {
      if (g.global().kind() == GlobalKind.ATTRIBUTE
          && !org.shadeweaver.emit.Profile.MESH_ATTRIBUTES.containsKey(g.name())) {
        diagnostics.error(DiagnosticCode.WEAVE_NO_ATTRIBUTE, g.global().position(), "the mesh layout has"
            + " no attribute '" + g.name() + "' (it has " + String.join(", ",
            new java.util.TreeSet<>(org.shadeweaver.emit.Profile.MESH_ATTRIBUTES.keySet())) + ")");
      }
    }
    return diagnostics.hasErrors() ? null : program;
  }

  /**
   * The vertex-stage atom that writes {@code varying}: the first (load order) with a return of
   * that name, or its variant when one of {@code variants} exists; null when none does.
   */
  public static Atom provider(AtomLibrary library, String varying, List<String> variants) {
    for (Atom a : library.atoms()) {
      if (a.stage() != Stage.VERTEX || a.name().contains(AtomLibrary.VARIANT)) continue;
      for (Port r : a.returns()) if (r.name().equals(varying)) return library.resolve(a.name(), variants);
    }
    return null;
  }

  /**
   * The type a varying leaves the vertex stage with: its provider's return type when that is
   * more specific than the varying's declared type (a unit vector), else the declared type.
   */
  public static org.shadeweaver.types.SemanticType writtenType(AtomLibrary library,
      org.shadeweaver.atoms.Global varying, List<String> variants) {
    Atom p = provider(library, varying.name(), variants);
    Port r = p == null ? null : p.output(varying.name());
    return r != null && r.type().isCoveredBy(varying.type()) ? r.type() : varying.type();
  }
}
