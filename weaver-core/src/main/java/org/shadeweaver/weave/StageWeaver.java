package org.shadeweaver.weave;

import java.util.ArrayList;
import java.util.List;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.program.WovenProgram;
import org.shadeweaver.search.CoercionSearch;
import org.shadeweaver.source.Diagnostics;

/**
 * Weaves one stage (AST paper, section 5) from its spec: instantiate a node per spec node (ids by
 * position, from 1) and the terminal, alpha-rename, match inputs to outputs from the terminal up,
 * assemble. The fragment and the vertex stage both come through here, so moving work between stages
 * is a change of specs, not of pipelines.
 */
public final class StageWeaver {
  private final AtomLibrary library;
  private final org.shadeweaver.space.LocalFrame frame;
  private final CoercionSearch fragmentSearch;
  private final CoercionSearch vertexSearch;

  /**
   * A weaver of stages with each stage's coercion search.
   *
   * @param library the atoms
   * @param fragmentSearch the fragment stage's coercion search
   * @param vertexSearch the vertex stage's coercion search
   * @param frame which space-free varyings are constants of the tangent frame
   */
  public StageWeaver(
      AtomLibrary library,
      CoercionSearch fragmentSearch,
      CoercionSearch vertexSearch,
      org.shadeweaver.space.LocalFrame frame) {
    this.frame = frame;
    this.library = library;
    this.fragmentSearch = fragmentSearch;
    this.vertexSearch = vertexSearch;
  }

  /**
   * The woven stage, or null after reporting errors.
   *
   * @param spec what to weave
   * @param names the allocator of the stage's identifiers
   * @param diagnostics where a param nothing feeds is reported
   * @return the woven stage, or null
   */
  public WovenProgram weave(StageSpec spec, NameAllocator names, Diagnostics diagnostics) {
    List<ProgramNode> nodes = instantiate(spec);
    Renamer.rename(nodes.subList(0, nodes.size() - 1), library, names);
    for (int i = 0; i < spec.nodes().size(); i++) {
      spec.nodes().get(i).writes().forEach(nodes.get(i)::writeGlobal);
    }
    CoercionSearch search = spec.stage() == Stage.VERTEX ? vertexSearch : fragmentSearch;
    InputMatcher matcher =
        new InputMatcher(
            library,
            search,
            names,
            spec.readType(),
            spec.hoistUniforms(),
            spec.stage() == Stage.FRAGMENT,
            frame,
            diagnostics);
    InputMatcher.Matched matched = matcher.match(spec.arrows(), nodes, nodes.size() + 1);
    if (diagnostics.hasErrors()) return null;
    return ProgramAssembler.assemble(spec, nodes, matched, matcher.decisions(), library);
  }

  private static List<ProgramNode> instantiate(StageSpec spec) {
    List<ProgramNode> nodes = new ArrayList<>(spec.nodes().size() + 1);
    for (StageSpec.StageNode n : spec.nodes()) {
      ProgramNode p = ProgramNode.forAtom(nodes.size() + 1, n.atom(), n.treeNode(), n.features());
      n.bindings().forEach(p::bind);
      nodes.add(p);
    }
    nodes.add(ProgramNode.terminal(nodes.size() + 1, spec.terminal()));
    return nodes;
  }
}
