package org.shadeweaver.weave;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.GlobalKind;
import org.shadeweaver.atoms.Operation;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.source.Position;
import org.shadeweaver.tree.Arrow;
import org.shadeweaver.tree.Endpoint;
import org.shadeweaver.tree.TreeNode;
import org.shadeweaver.types.SemanticType;

/**
 * Moves nodes from the fragment stage to the vertex stage (space-free paper, section 2.3: affine
 * work on interpolated values runs per vertex and is interpolated). A moved node runs in the
 * vertex stage and writes each return into a new varying; in the fragment stage a reader node of
 * the same name takes its place, so the arrows out of it are unchanged. A varying the moved node
 * reads by default is computed in the vertex stage by that varying's own vertex atom, linked to
 * it by a pinned arrow. Both stages then go through {@link StageWeaver} as usual.
 *
 * @param fragment the fragment spec with readers in place of the moved nodes
 * @param vertexNodes what the vertex stage computes for them, in topological order
 * @param vertexArrows the arrows between those
 * @param varyings the varyings the moved nodes write (no other vertex atom provides them)
 */
public record PerVertexSplit(StageSpec fragment, List<StageSpec.StageNode> vertexNodes,
    List<Arrow> vertexArrows, Set<String> varyings) {
  public PerVertexSplit {
    vertexNodes = List.copyOf(vertexNodes);
    vertexArrows = List.copyOf(vertexArrows);
    varyings = Set.copyOf(varyings);
  }

  /** Nothing moved. */
  public static PerVertexSplit none(StageSpec fragment) {
    return new PerVertexSplit(fragment, List.of(), List.of(), Set.of());
  }

  /** Moves the nodes of {@code moved} (tree ids) of a fragment spec whose variables are bound. */
  public static PerVertexSplit of(StageSpec fragment, Set<String> moved, AtomLibrary library,
      List<String> variants) {
    if (moved.isEmpty()) return none(fragment);
    List<StageSpec.StageNode> fragmentNodes = new ArrayList<>();
    List<StageSpec.StageNode> vertexNodes = new ArrayList<>();
    List<Arrow> vertexArrows = new ArrayList<>();
    Set<String> varyings = new LinkedHashSet<>();
    for (StageSpec.StageNode n : fragment.nodes()) {
      if (!moved.contains(n.treeNode().id())) {
        fragmentNodes.add(n);
        continue;
      }
      Map<String, String> writes = new HashMap<>();
      for (Port r : n.atom().returns()) writes.put(r.name(), varyingName(r, n));
      varyings.addAll(writes.values());
      addProviders(n, library, variants, vertexNodes, vertexArrows);
      vertexNodes.add(new StageSpec.StageNode(n.treeNode(), n.atom(), n.features(), n.bindings(),
          writes));
      fragmentNodes.add(StageSpec.StageNode.of(n.treeNode(), reader(n, writes), n.features(),
          Map.of()));
    }
    for (Arrow a : fragment.arrows()) {
      if (moved.contains(a.from().node()) && moved.contains(a.to().node())) vertexArrows.add(a);
    }
    StageSpec split = new StageSpec(fragment.shaderName(), fragment.treePath(), fragment.stage(),
        fragmentNodes, fragment.arrows(), fragment.terminal(), fragment.readType(),
        fragment.hoistUniforms());
    return new PerVertexSplit(split, vertexNodes, vertexArrows, varyings);
  }

  /** For each param whose default is a varying: its vertex atom, pinned to the param. */
  private static void addProviders(StageSpec.StageNode n, AtomLibrary library,
      List<String> variants, List<StageSpec.StageNode> out, List<Arrow> arrows) {
    for (Port p : n.atom().params()) {
      if (p.defaultGlobal() == null) continue;
      Global g = n.atom().global(p.defaultGlobal());
      if (g == null) g = library.global(p.defaultGlobal());
      if (g == null || g.kind() != GlobalKind.VARYING) continue;
      Atom provider = VertexStage.provider(library, g.name(), variants);
      if (provider == null) continue;
      String id = n.treeNode().id() + "." + p.name();
      Position at = n.treeNode().position();
      Map<String, String> bindings = new HashMap<>();
      String space = n.bindings().values().stream().findFirst().orElse(null);
      for (Port q : provider.returns()) {
        for (String slot : q.type().slots()) {
          if (slot != null && slot.startsWith("$") && space != null) bindings.put(slot, space);
        }
      }
      out.add(StageSpec.StageNode.of(new TreeNode(id, provider.name(), at), provider, List.of(),
          bindings));
      arrows.add(new Arrow(new Endpoint(id, g.name(), at),
          new Endpoint(n.treeNode().id(), p.name(), at)));
    }
  }

  /** The varying a moved node's return travels in: port and node id, as an identifier. */
  private static String varyingName(Port r, StageSpec.StageNode n) {
    return r.name() + "_" + n.treeNode().id().replaceAll("[^A-Za-z0-9]", "_");
  }

  /** The fragment stage's stand-in: the same returns, each read from its varying. */
  private static Atom reader(StageSpec.StageNode n, Map<String, String> writes) {
    Atom a = n.atom();
    List<Port> returns = new ArrayList<>();
    List<Global> globals = new ArrayList<>();
    StringBuilder body = new StringBuilder();
    for (Port r : a.returns()) {
      SemanticType t = r.type().bind(n.bindings());
      String varying = writes.get(r.name());
      returns.add(new Port(r.name(), t, null, r.doc(), r.position()));
      globals.add(new Global(varying, GlobalKind.VARYING, t, r.doc() + " (per vertex)",
          r.position()));
      body.append(body.length() == 0 ? "" : "\n").append(r.name()).append(" = ").append(varying)
          .append(';');
    }
    List<String> docs = List.of("Computed per vertex and interpolated (space-free paper, 2.3):"
        + " affine in its inputs, so interpolation keeps it exact.");
    return new Atom(a.name(), a.stage(), List.of(), returns, globals, List.of(), List.of(), -1,
        Set.of(), false, false, docs, Operation.INDEPENDENT, body.toString(), a.position(), null);
  }
}
