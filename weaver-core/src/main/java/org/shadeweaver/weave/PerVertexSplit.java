package org.shadeweaver.weave;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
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
 * work on interpolated values runs per vertex and is interpolated). A moved node runs in the vertex
 * stage and writes each return into a new varying; in the fragment stage a reader node of the same
 * name takes its place, so the arrows out of it are unchanged. A varying the moved node reads by
 * default is computed in the vertex stage by that varying's own vertex atom, linked to it by a
 * pinned arrow. Both stages then go through {@link StageWeaver} as usual.
 *
 * @param fragment the fragment spec with readers in place of the moved nodes
 * @param vertexNodes what the vertex stage computes for them, in topological order
 * @param vertexArrows the arrows between those
 * @param varyings the varyings the moved nodes write (no other vertex atom provides them)
 */
public record PerVertexSplit(
    StageSpec fragment,
    List<StageSpec.StageNode> vertexNodes,
    List<Arrow> vertexArrows,
    Set<String> varyings) {
  /**
   * Copies the collections.
   *
   * @param fragment the fragment spec with readers in place of the moved nodes
   * @param vertexNodes the moved nodes
   * @param vertexArrows the arrows between those
   * @param varyings the varyings the moved nodes write
   */
  public PerVertexSplit {
    vertexNodes = List.copyOf(vertexNodes);
    vertexArrows = List.copyOf(vertexArrows);
    varyings = Set.copyOf(varyings);
  }

  /**
   * Nothing moved.
   *
   * @param fragment the fragment spec
   * @return a split that moves nothing
   */
  public static PerVertexSplit none(StageSpec fragment) {
    return new PerVertexSplit(fragment, List.of(), List.of(), Set.of());
  }

  /**
   * Moves the nodes of {@code moved} (tree ids) of a fragment spec whose variables are bound.
   * {@code conversions} names, per moved node, the spaces its results are also taken to in the
   * vertex stage before interpolation (for consumers there), each in a varying of its own.
   *
   * @param fragment the fragment spec, variables bound
   * @param moved the tree ids to move
   * @param conversions tree id to the spaces its results are also taken to per vertex
   * @param library the atoms
   * @param variants the variant names the weave asks for
   * @return the split
   */
  public static PerVertexSplit of(
      StageSpec fragment,
      Set<String> moved,
      Map<String, Set<String>> conversions,
      AtomLibrary library,
      List<String> variants) {
    if (moved.isEmpty()) return none(fragment);
    List<StageSpec.StageNode> fragmentNodes = new ArrayList<>();
    List<StageSpec.StageNode> vertexNodes = new ArrayList<>();
    List<Arrow> vertexArrows = new ArrayList<>();
    Set<String> varyings = new LinkedHashSet<>();
    // Indexed once: every moved node asks who reads it.
    Map<String, StageSpec.StageNode> byId = new HashMap<>();
    for (StageSpec.StageNode m : fragment.nodes()) byId.put(m.treeNode().id(), m);
    Map<String, List<Arrow>> arrowsFrom = new HashMap<>();
    for (Arrow a : fragment.arrows())
      arrowsFrom.computeIfAbsent(a.from().node(), k -> new ArrayList<>()).add(a);
    for (StageSpec.StageNode n : fragment.nodes()) {
      if (!moved.contains(n.treeNode().id())) {
        fragmentNodes.add(n);
        continue;
      }
      Set<String> spaces = conversions.getOrDefault(n.treeNode().id(), Set.of());
      Map<String, String> writes = new HashMap<>();
      if (readInItsOwnSpace(spaces, arrowsFrom.getOrDefault(n.treeNode().id(), List.of()), byId)) {
        for (Port r : n.atom().returns()) writes.put(r.name(), varyingName(r, n, null));
      } else {
        // Every consumer takes a converted copy: the results stay locals of the vertex stage.
        for (Port r : n.atom().returns())
          if (!r.type().hasVariables()) writes.put(r.name(), varyingName(r, n, null));
      }
      addProviders(n, library, variants, vertexNodes, vertexArrows);
      vertexNodes.add(
          new StageSpec.StageNode(n.treeNode(), n.atom(), n.features(), n.bindings(), writes));
      List<Conversion> converted = new ArrayList<>();
      for (String space : spaces) {
        for (Port r : n.atom().returns()) {
          if (!r.type().hasVariables()) continue;
          Conversion c =
              new Conversion(r, space, r.name() + "_" + lower(space), varyingName(r, n, space));
          converted.add(c);
          addConverter(n, c, vertexNodes, vertexArrows);
        }
      }
      Map<String, String> read = new LinkedHashMap<>(writes);
      for (Conversion c : converted) read.put(c.port(), c.varying());
      varyings.addAll(read.values());
      fragmentNodes.add(
          StageSpec.StageNode.of(n.treeNode(), reader(n, read, converted), n.features(), Map.of()));
    }
    for (Arrow a : fragment.arrows()) {
      if (moved.contains(a.from().node()) && moved.contains(a.to().node())) vertexArrows.add(a);
    }
    StageSpec split =
        new StageSpec(
            fragment.shaderName(),
            fragment.treePath(),
            fragment.stage(),
            fragmentNodes,
            fragment.arrows(),
            fragment.terminal(),
            fragment.readType(),
            fragment.hoistUniforms());
    return new PerVertexSplit(split, vertexNodes, vertexArrows, varyings);
  }

  /** For each param whose default is a varying: its vertex atom, pinned to the param. */
  private static void addProviders(
      StageSpec.StageNode n,
      AtomLibrary library,
      List<String> variants,
      List<StageSpec.StageNode> out,
      List<Arrow> arrows) {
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
      out.add(
          StageSpec.StageNode.of(
              new TreeNode(id, provider.name(), at), provider, List.of(), bindings));
      arrows.add(
          new Arrow(new Endpoint(id, g.name(), at), new Endpoint(n.treeNode().id(), p.name(), at)));
    }
  }

  /**
   * True when some consumer of the moved node reads its results in the node's own space: a
   * fixed-space node, or a space-free one in a space it is not converted to.
   */
  private static boolean readInItsOwnSpace(
      Set<String> converted, List<Arrow> out, Map<String, StageSpec.StageNode> byId) {
    if (converted.isEmpty()) return true;
    for (Arrow a : out) {
      StageSpec.StageNode m = byId.get(a.to().node());
      if (m == null) return true;
      if (m.bindings().isEmpty()) {
        if (!converted.containsAll(fixedSpaces(m, a.to().port()))) return true;
      } else if (!converted.containsAll(m.bindings().values())) return true;
    }
    return false;
  }

  /**
   * The spaces a fixed-space consumer's inputs name (the pinned one's, else every input's): when
   * each is a space the moved node's results are converted to, the consumer takes a converted copy
   * (ParallaxOcclusion's tangent-space view vector), and the unconverted varying would be dead. A
   * consumer that names no space gets {@code ""}, which no conversion matches.
   */
  private static Set<String> fixedSpaces(StageSpec.StageNode m, String port) {
    Set<String> out = new LinkedHashSet<>();
    for (Port p : m.atom().params()) {
      if (port != null && !port.equals(p.name())) continue;
      boolean hasBasis = p.type().axes().stream().anyMatch(x -> x.name().equals("basis"));
      String code = hasBasis ? p.type().code("basis") : null;
      if (code != null) out.add(code);
    }
    if (out.isEmpty()) out.add("");
    return out;
  }

  /** A moved node's return, also taken to another space in the vertex stage. */
  private record Conversion(Port ret, String space, String port, String varying) {}

  /**
   * A vertex-stage node that reads the moved node's return in another space (the matcher adds the
   * coercion) and writes it to its own varying.
   */
  private static void addConverter(
      StageSpec.StageNode n, Conversion c, List<StageSpec.StageNode> out, List<Arrow> arrows) {
    Port r = c.ret();
    SemanticType there = r.type().bind(n.bindings()).with("basis", c.space());
    Position at = n.treeNode().position();
    Atom a = n.atom();
    Atom converter =
        new Atom(
            a.name(),
            org.shadeweaver.atoms.Stage.VERTEX,
            List.of(new Port("value", there, null, r.doc(), r.position())),
            List.of(new Port(c.port(), there, null, r.doc(), r.position())),
            List.of(),
            List.of(),
            List.of(),
            -1,
            Set.of(),
            false,
            false,
            List.of("Taken to " + c.space() + " space per vertex, before interpolation."),
            Operation.INDEPENDENT,
            c.port() + " = value;",
            a.position(),
            null);
    String id = n.treeNode().id() + "." + lower(c.space());
    out.add(
        new StageSpec.StageNode(
            new TreeNode(id, a.name(), at),
            converter,
            List.of(),
            Map.of(),
            Map.of(c.port(), c.varying())));
    arrows.add(
        new Arrow(new Endpoint(n.treeNode().id(), r.name(), at), new Endpoint(id, "value", at)));
  }

  private static String lower(String space) {
    return space.toLowerCase(java.util.Locale.ROOT);
  }

  /** The varying a moved node's return travels in: port, node id and space, as an identifier. */
  private static String varyingName(Port r, StageSpec.StageNode n, String space) {
    return r.name()
        + "_"
        + n.treeNode().id().replaceAll("[^A-Za-z0-9]", "_")
        + (space == null ? "" : "_" + lower(space));
  }

  /**
   * The fragment stage's stand-in: the same returns, each read from its varying, and a return for
   * each conversion (the value in another space), so consumers there take that one.
   */
  private static Atom reader(
      StageSpec.StageNode n, Map<String, String> writes, List<Conversion> converted) {
    Atom a = n.atom();
    List<Port> returns = new ArrayList<>();
    List<Global> globals = new ArrayList<>();
    StringBuilder body = new StringBuilder();
    List<Port> all = new ArrayList<>(a.returns());
    Map<String, SemanticType> types = new HashMap<>();
    for (Port r : a.returns()) types.put(r.name(), r.type().bind(n.bindings()));
    for (Conversion c : converted) {
      SemanticType there = types.get(c.ret().name()).with("basis", c.space());
      all.add(new Port(c.port(), there, null, c.ret().doc(), c.ret().position()));
      types.put(c.port(), there);
    }
    for (Port r : all) {
      SemanticType t = types.get(r.name());
      String varying = writes.get(r.name());
      if (varying == null) continue;
      returns.add(new Port(r.name(), t, null, r.doc(), r.position()));
      globals.add(
          new Global(varying, GlobalKind.VARYING, t, r.doc() + " (per vertex)", r.position()));
      body.append(body.length() == 0 ? "" : "\n")
          .append(r.name())
          .append(" = ")
          .append(varying)
          .append(';');
    }
    List<String> docs =
        List.of(
            "Computed per vertex and interpolated (space-free paper, 2.3):"
                + " affine in its inputs, so interpolation keeps it exact.");
    return new Atom(
        a.name(),
        a.stage(),
        List.of(),
        returns,
        globals,
        List.of(),
        List.of(),
        -1,
        Set.of(),
        false,
        false,
        docs,
        Operation.INDEPENDENT,
        body.toString(),
        a.position(),
        null);
  }
}
