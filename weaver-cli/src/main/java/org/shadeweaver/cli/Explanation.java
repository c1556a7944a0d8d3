package org.shadeweaver.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.program.LinkDecision;
import org.shadeweaver.program.WovenNode;
import org.shadeweaver.program.WovenProgram;
import org.shadeweaver.space.SpaceChoice;

/**
 * What {@code weaver explain} prints: for every input of every atom node and of the terminal, the
 * link the weaver chose, its coercion path, the runner-up and why it lost, and each node's stage
 * and (space-free nodes) space. Built from weaver-core's records ({@link LinkDecision}, {@link
 * SpaceChoice}); JSON through Jackson, shaped as docs/explain.schema.json says.
 */
final class Explanation {
  private static final ObjectMapper JSON =
      new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

  private final WeaveResult result;

  Explanation(WeaveResult result) {
    this.result = result;
  }

  /** The stages woven, fragment first. */
  private List<WovenProgram> programs() {
    List<WovenProgram> out = new ArrayList<>();
    out.add(result.program());
    if (result.vertex() != null) out.add(result.vertex().program());
    return out;
  }

  /** The explanation as JSON (two-space indent, keys in a fixed order, a final newline). */
  String json() {
    ObjectNode root = JSON.createObjectNode();
    root.put("shader", result.program().shaderName());
    root.put("tree", result.program().treePath());
    ArrayNode stages = root.putArray("stages");
    for (WovenProgram p : programs()) {
      ObjectNode stage = stages.addObject();
      stage.put("stage", lower(p.stage().name()));
      ArrayNode nodes = stage.putArray("nodes");
      for (WovenNode n : p.nodes()) {
        if (n.role() == WovenNode.Role.COERCION) continue;
        ObjectNode node = nodes.addObject();
        node.put("id", n.id());
        node.put("role", lower(n.role().name()));
        node.put("tree", n.treeId());
        node.put("atom", n.atomName());
        node.put("frequency", lower(n.frequency().name()));
        space(node, n);
        ArrayNode inputs = node.putArray("inputs");
        for (LinkDecision d : p.decisionsFor(n.id())) inputs.add(decision(d));
      }
    }
    try {
      return JSON.writeValueAsString(root) + "\n";
    } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
      throw new IllegalStateException("a JSON tree of strings and numbers always serializes", e);
    }
  }

  /** The space chosen for a space-free node, what it could have been, and the runner-up's. */
  private void space(ObjectNode node, WovenNode n) {
    SpaceChoice choice = result.spaces();
    String chosen = choice == null || n.treeId() == null ? null : choice.spaces().get(n.treeId());
    if (chosen == null) {
      node.putNull("space");
      return;
    }
    ObjectNode space = node.putObject("space");
    space.put("chosen", chosen);
    ArrayNode allowed = space.putArray("allowed");
    for (String s : choice.candidates().getOrDefault(n.treeId(), List.of())) allowed.add(s);
    String runnerUp = choice.runnerUp() == null ? null : choice.runnerUp().get(n.treeId());
    space.put("runnerUp", runnerUp);
    space.put("perVertex", choice.perVertex().contains(n.treeId()));
  }

  private static ObjectNode decision(LinkDecision d) {
    ObjectNode o = JSON.createObjectNode();
    o.put("param", d.param());
    o.put("type", d.target().toString());
    o.put("source", lower(d.source().name()).replace('_', '-'));
    o.set("chosen", candidate(d.chosen()));
    if (d.runnerUp() == null) {
      o.putNull("runnerUp");
    } else {
      o.set("runnerUp", candidate(d.runnerUp()));
    }
    o.put("reason", d.reason());
    ArrayNode unreachable = o.putArray("unreachable");
    for (LinkDecision.Candidate c : d.unreachable()) {
      ObjectNode u = unreachable.addObject();
      u.put("node", c.treeId());
      u.put("port", c.port());
      u.put("type", c.type().toString());
    }
    return o;
  }

  private static ObjectNode candidate(LinkDecision.Candidate c) {
    ObjectNode o = JSON.createObjectNode();
    o.put("node", c.treeId());
    o.put("port", c.port());
    o.put("type", c.type().toString());
    ArrayNode steps = o.putArray("steps");
    for (LinkDecision.Step s : c.steps()) {
      ObjectNode step = steps.addObject();
      step.put("coercion", s.coercion());
      step.put("from", s.from().toString());
      step.put("to", s.to().toString());
      step.put("cost", s.cost());
    }
    o.put("cost", c.cost());
    return o;
  }

  /** The explanation for people: one block per node, one line per input and its runner-up. */
  String text() {
    StringBuilder out = new StringBuilder();
    out.append("shader \"")
        .append(result.program().shaderName())
        .append("\" from ")
        .append(result.program().treePath())
        .append('\n');
    for (WovenProgram p : programs()) {
      out.append('\n').append(lower(p.stage().name())).append(" stage\n");
      for (WovenNode n : p.nodes()) {
        if (n.role() == WovenNode.Role.COERCION) continue;
        out.append("  ").append(n.label()).append(", per ").append(lower(n.frequency().name()));
        String space = spaceText(n);
        if (space != null) out.append(", ").append(space);
        out.append('\n');
        for (LinkDecision d : p.decisionsFor(n.id())) {
          out.append("    ")
              .append(d.param())
              .append(" : ")
              .append(d.target())
              .append(" <- ")
              .append(describe(d.chosen(), d.source()))
              .append('\n');
          if (d.runnerUp() != null) {
            out.append("      runner-up ")
                .append(describe(d.runnerUp(), null))
                .append(": ")
                .append(d.reason())
                .append('\n');
          } else {
            out.append("      (").append(d.reason()).append(")\n");
          }
          for (LinkDecision.Candidate c : d.unreachable()) {
            out.append("      cannot reach it: ")
                .append(c.treeId())
                .append('.')
                .append(c.port())
                .append(" (")
                .append(c.type())
                .append(")\n");
          }
        }
      }
    }
    return out.toString();
  }

  private String spaceText(WovenNode n) {
    SpaceChoice choice = result.spaces();
    if (choice == null || n.treeId() == null) return null;
    String chosen = choice.spaces().get(n.treeId());
    if (chosen == null) return null;
    String runnerUp = choice.runnerUp() == null ? null : choice.runnerUp().get(n.treeId());
    return SpaceChoice.spaceName(chosen)
        + " space ("
        + chosen
        + ") of "
        + String.join(", ", choice.candidates().getOrDefault(n.treeId(), List.of()))
        + (runnerUp == null ? "" : "; runner-up program has it in " + runnerUp);
  }

  /** {@code light.L VEC3_W_VEC -[NormalizeDirection 9]-> VEC3_U_W_VEC (cost 9)}. */
  private static String describe(
      LinkDecision.Candidate c, org.shadeweaver.program.LinkSource source) {
    StringBuilder s = new StringBuilder();
    if (c.treeId() != null) {
      s.append(c.treeId()).append('.').append(c.port());
    } else if (source == org.shadeweaver.program.LinkSource.CONSTANT) {
      s.append("constant ").append(c.port());
    } else if (source == org.shadeweaver.program.LinkSource.NEW_UNIFORM) {
      s.append("new uniform ").append(c.port());
    } else {
      s.append("default global ").append(c.port());
    }
    s.append(' ').append(c.type());
    for (LinkDecision.Step step : c.steps()) {
      s.append(" -[")
          .append(step.coercion())
          .append(' ')
          .append(step.cost())
          .append("]-> ")
          .append(step.to());
    }
    s.append(" (cost ").append(c.cost()).append(')');
    return s.toString();
  }

  private static String lower(String s) {
    return s.toLowerCase(Locale.ROOT);
  }
}
