package org.shadeweaver.weave;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.GlobalKind;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.program.WovenGlobal;
import org.shadeweaver.program.WovenProgram;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.space.SpaceModel;
import org.shadeweaver.tree.TreeNode;
import org.shadeweaver.types.SemanticType;

/**
 * The spec of the vertex stage a fragment program needs: for each varying the fragment stage reads,
 * the vertex-stage atom that returns it (writing the varying directly), plus {@code VertexPosition}
 * for {@code gl_Position}. The same matching links their inputs to mesh attributes and uniforms
 * (their defaults, coerced), so a world-space position computed for one varying serves all. Only
 * what is read is computed. Nodes moved from the fragment stage ({@link PerVertexSplit}) come after
 * the varyings' atoms.
 */
public final class VertexStage {
  /** The vertex atom whose return feeds gl_Position. */
  public static final String POSITION_ATOM = "VertexPosition";

  /** The variant a coercion has for the vertex stage, when its usual body reads varyings. */
  public static final String VARIANT = AtomLibrary.VERTEX_STAGE_VARIANT;

  private VertexStage() {}

  /**
   * The spec, or null after reporting a varying no vertex atom provides.
   *
   * @param fragment the woven fragment stage, whose varyings the vertex stage writes
   * @param library the atoms, for the varyings' providers
   * @param terminal the vertex terminal, which takes the clip-space position
   * @param variants the variant names the weave asks for
   * @param moved the nodes space inference moved to the vertex stage
   * @param diagnostics where a varying without a provider is reported
   * @return the vertex stage's spec, or null
   */
  public static StageSpec spec(
      WovenProgram fragment,
      AtomLibrary library,
      Atom terminal,
      List<String> variants,
      PerVertexSplit moved,
      Diagnostics diagnostics) {
    List<StageSpec.StageNode> nodes = new ArrayList<>();
    Position here = Position.synthetic("vertex stage");
    for (WovenGlobal v : fragment.reads()) {
      if (v.kind() != GlobalKind.VARYING || moved.varyings().contains(v.name())) continue;
      Atom provider = provider(library, v.baseName(), variants);
      if (provider == null) {
        diagnostics.error(
            DiagnosticCode.WEAVE_NO_PROVIDER,
            v.global().position(),
            "no vertex-stage atom returns varying '"
                + v.name()
                + "' ("
                + v.type()
                + "); add one with '@stage vertex' and '@return "
                + v.name()
                + ":"
                + v.global().type()
                + "'");
        continue;
      }
      String port = v.baseName();
      nodes.add(
          new StageSpec.StageNode(
              new TreeNode(v.name(), provider.name(), here),
              provider,
              List.of(),
              v.bindings(),
              Map.of(port, v.name())));
    }
    Atom position = library.atom(POSITION_ATOM);
    if (position == null || position.stage() != Stage.VERTEX) {
      diagnostics.error(
          DiagnosticCode.WEAVE_NO_PROVIDER,
          here,
          "no vertex-stage atom '" + POSITION_ATOM + "' gives the clip-space position");
      return null;
    }
    if (diagnostics.hasErrors()) return null;
    nodes.addAll(moved.vertexNodes());
    nodes.add(
        StageSpec.StageNode.of(
            new TreeNode("position", POSITION_ATOM, here), position, List.of(), Map.of()));
    return new StageSpec(
        fragment.shaderName(),
        fragment.treePath(),
        Stage.VERTEX,
        nodes,
        moved.vertexArrows(),
        terminal,
        Global::type,
        moved.fragment().hoistUniforms());
  }

  /**
   * Reports every attribute the woven vertex stage reads that the mesh layout lacks.
   *
   * @param vertex the woven vertex stage
   * @param diagnostics where a missing attribute is reported
   */
  public static void checkAttributes(WovenProgram vertex, Diagnostics diagnostics) {
    for (WovenGlobal g : vertex.reads()) {
      if (g.kind() != GlobalKind.ATTRIBUTE || Profile.MESH_ATTRIBUTES.containsKey(g.name())) {
        continue;
      }
      diagnostics.error(
          DiagnosticCode.WEAVE_NO_ATTRIBUTE,
          g.global().position(),
          "the mesh layout has no attribute '"
              + g.name()
              + "' (it has "
              + String.join(", ", new TreeSet<>(Profile.MESH_ATTRIBUTES.keySet()))
              + ")");
    }
  }

  /**
   * The coercions a stage may use, with the given variants: none that reads a global its stage
   * lacks (attributes in the fragment stage, varyings in the vertex stage); in the vertex stage,
   * each coercion's {@link #VARIANT} variant where it has one; and each basis change by a transform
   * {@code spaces} declares unitary in its {@link AtomLibrary#UNITARY_VARIANT} variant where it has
   * one (a normal by the matrix itself: the inverse transpose of a unitary matrix, so no normal
   * matrix is read). The weaver asks for both; a weave's own variant list cannot.
   *
   * @param library the atoms
   * @param variants the variant names the weave asks for
   * @param stage the stage the coercions run in
   * @param spaces which transforms the application declared unitary
   * @return the coercions, cost then name order
   */
  public static List<Atom> coercions(
      AtomLibrary library, List<String> variants, Stage stage, SpaceModel spaces) {
    List<String> asked = new ArrayList<>();
    if (stage == Stage.VERTEX) asked.add(VARIANT);
    for (String v : variants) {
      if (!AtomLibrary.WEAVER_VARIANTS.contains(v)) asked.add(v);
    }
    GlobalKind lacking = stage == Stage.VERTEX ? GlobalKind.VARYING : GlobalKind.ATTRIBUTE;
    List<Atom> out = new ArrayList<>();
    for (Atom c : library.coercions(asked)) {
      if (spaces.keepsLength(c)) {
        c = library.resolve(c.name(), List.of(AtomLibrary.UNITARY_VARIANT));
      }
      if (c.globals().stream().noneMatch(g -> g.kind() == lacking)) out.add(c);
    }
    return out;
  }

  /**
   * The vertex-stage atom that writes {@code varying}: the first (load order) with a return of that
   * name, or its variant when one of {@code variants} exists; null when none does.
   *
   * @param library the atoms
   * @param varying the varying's name
   * @param variants the variant names the weave asks for
   * @return the provider, or null
   */
  public static Atom provider(AtomLibrary library, String varying, List<String> variants) {
    Atom a = library.vertexProvider(varying);
    return a == null ? null : library.resolve(a.name(), variants);
  }

  /**
   * The type a varying leaves the vertex stage with: its provider's return type when that is more
   * specific than the varying's declared type (a unit vector), else the declared type.
   *
   * @param library the atoms
   * @param varying the varying as a fragment atom declares it
   * @param variants the variant names the weave asks for
   * @return the type the vertex stage writes it with
   */
  public static SemanticType writtenType(
      AtomLibrary library, Global varying, List<String> variants) {
    Atom p = provider(library, varying.name(), variants);
    Port r = p == null ? null : p.output(varying.name());
    return r != null && r.type().isCoveredBy(varying.type()) ? r.type() : varying.type();
  }
}
