package org.shadeweaver.weave;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.Supplier;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.GlobalKind;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.program.LinkSource;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.tree.Arrow;

/**
 * Reports the links a tree leaves implicit (the AST paper's section 7.2: two inputs fed by one
 * output, dependencies left implicit in a global), each with the pinned arrow or binding that says
 * the intent: a link decided only by arrow or declaration order, a parent none of whose outputs is
 * read, one output feeding two params through unpinned arrows, one default uniform read by several
 * nodes of one atom, a pin another arrow overrides. Warnings; {@code --strict} makes them errors.
 */
final class Ambiguity {
  /** One output of a parent an input could read. */
  record Option(ProgramNode parent, int output) {}

  /**
   * How one param was matched: the output chosen (null: a default, constant or new uniform), the
   * other outputs that rank the same but for arrow and declaration order, every output that fits,
   * whether an arrow pins the param, and the default global that would fit without a parent.
   */
  record Decision(
      Port param,
      Option chosen,
      List<Option> ties,
      List<Option> options,
      boolean pinned,
      String defaultGlobal) {}

  /** An arrow into a node that reads none of its parent's outputs. */
  record Unused(ProgramNode node, ProgramNode parent, Arrow arrow, Supplier<String> suggestion) {}

  private final AtomLibrary library;
  private final Diagnostics diagnostics;

  Ambiguity(AtomLibrary library, Diagnostics diagnostics) {
    this.library = library;
    this.diagnostics = diagnostics;
  }

  /** Checks one matched node; unused parents are collected, reported once the dead are known. */
  void node(
      ProgramNode n,
      List<Decision> decisions,
      List<Arrow> arrows,
      Map<String, ProgramNode> byTreeId,
      List<Unused> unused) {
    pinsOverridden(n, arrows);
    Set<Option> chosen = new LinkedHashSet<>();
    for (Decision d : decisions) if (d.chosen() != null) chosen.add(d.chosen());
    for (Decision d : decisions) {
      if (d.chosen() == null || d.pinned()) continue;
      List<Option> losers = new ArrayList<>();
      for (Option t : d.ties()) if (!chosen.contains(t)) losers.add(t);
      if (losers.isEmpty()) continue;
      List<String> others = new ArrayList<>();
      for (Option t : losers) others.add("'" + output(t) + "'");
      diagnostics.warning(
          DiagnosticCode.WEAVE_ORDER_DECIDED,
          arrowPosition(n, d.chosen().parent(), arrows),
          "param '"
              + d.param().name()
              + "' of "
              + n.label()
              + " reads '"
              + output(d.chosen())
              + "' only because "
              + (losers.get(0).parent() == d.chosen().parent()
                  ? "that return is declared first"
                  : "its arrow comes first")
              + " ("
              + String.join(", ", others)
              + " would fit as well); pin the arrow to say which: "
              + pin(d.chosen(), n, d.param()));
    }
    sharedOutputs(n, decisions, arrows);
    Set<ProgramNode> read = new LinkedHashSet<>();
    for (Link l : n.links())
      if (l.value().root().producer() != null) read.add(l.value().root().producer());
    // Per unpinned param, each parent's first fitting output: a node fed by many arrows (a sum of
    // thousands of terms) looks each parent up instead of scanning every option for each.
    Map<Port, Map<ProgramNode, Option>> firstOptions = new LinkedHashMap<>();
    for (Decision d : decisions) {
      if (d.pinned()) continue;
      Map<ProgramNode, Option> first = new IdentityHashMap<>();
      for (Option o : d.options()) first.putIfAbsent(o.parent(), o);
      firstOptions.put(d.param(), first);
    }
    Set<ProgramNode> reported = new LinkedHashSet<>();
    for (Arrow a : arrows) {
      ProgramNode parent = byTreeId.get(a.from().node());
      if (parent == null || read.contains(parent) || !reported.add(parent)) continue;
      // Made only for a warning that is kept (a large tree can have tens of thousands).
      Supplier<String> suggestion =
          () -> {
            List<String> pins = new ArrayList<>();
            firstOptions.forEach(
                (param, first) -> {
                  Option o = first.get(parent);
                  if (o != null) pins.add(pin(o, n, param));
                });
            return pins.isEmpty()
                ? "no param of " + n.label() + " takes its outputs; remove the arrow"
                : "if it should feed another param, pin the arrow: " + String.join(" or ", pins);
          };
      unused.add(new Unused(n, parent, a, suggestion));
    }
  }

  /** Reports the arrows whose parent nothing reads, saying when that parent is left out. */
  void unusedParents(List<Unused> unused, Set<ProgramNode> dead) {
    for (Unused u : unused) {
      String id = u.parent().treeNode().id();
      diagnostics.warning(
          DiagnosticCode.WEAVE_UNUSED_PARENT,
          u.arrow().from().position(),
          () ->
              "the arrow '"
                  + u.arrow().from()
                  + " -> "
                  + u.arrow().to()
                  + "' feeds nothing: "
                  + u.node().label()
                  + " reads no output of '"
                  + id
                  + "'"
                  + (dead.contains(u.parent())
                      ? ", so '" + id + "' is left out (not emitted, nor its uniforms)"
                      : "")
                  + "; "
                  + u.suggestion().get());
    }
  }

  /**
   * One output feeding two or more params of a node, one of them through an unpinned arrow: the AST
   * paper's user-study failure (AddRgb doubling its one parent, the light vector taken for the view
   * vector).
   */
  private void sharedOutputs(ProgramNode n, List<Decision> decisions, List<Arrow> arrows) {
    Map<Option, List<Decision>> byOutput = new LinkedHashMap<>();
    for (Decision d : decisions) {
      if (d.chosen() != null) byOutput.computeIfAbsent(d.chosen(), k -> new ArrayList<>()).add(d);
    }
    for (Map.Entry<Option, List<Decision>> e : byOutput.entrySet()) {
      List<Decision> group = e.getValue();
      if (group.size() < 2 || group.stream().allMatch(Decision::pinned)) continue;
      List<String> params = new ArrayList<>();
      List<String> pins = new ArrayList<>();
      List<String> otherwise = new ArrayList<>();
      for (Decision d : group) {
        params.add("'" + d.param().name() + "'");
        pins.add(pin(e.getKey(), n, d.param()));
      }
      for (Decision d : group.subList(1, group.size())) {
        Option other = null;
        for (Option o : d.options()) if (!o.equals(e.getKey())) other = other == null ? o : other;
        if (other != null) {
          otherwise.add("'" + d.param().name() + "' could read '" + output(other) + "'");
        } else if (d.defaultGlobal() != null) {
          otherwise.add(
              "'" + d.param().name() + "' would read its default '" + d.defaultGlobal() + "'");
        }
      }
      diagnostics.warning(
          DiagnosticCode.WEAVE_SHARED_OUTPUT,
          arrowPosition(n, e.getKey().parent(), arrows),
          n.label()
              + " reads '"
              + output(e.getKey())
              + "' for each of "
              + String.join(", ", params)
              + (otherwise.isEmpty() ? "" : " (" + String.join("; ", otherwise) + ")")
              + "; pin the arrow to the param it feeds: "
              + String.join(" or ", pins)
              + "; or, if every one is meant, one pinned arrow per param: "
              + String.join(" and ", pins));
    }
  }

  /**
   * A plain arrow and an arrow pinned to one output of the same parent into the same node: the
   * plain arrow offers every output, so the pin says nothing.
   */
  private void pinsOverridden(ProgramNode n, List<Arrow> arrows) {
    Map<String, Arrow> plain = new LinkedHashMap<>();
    for (Arrow a : arrows) {
      if (a.to().port() == null && a.from().port() == null) plain.putIfAbsent(a.from().node(), a);
    }
    for (Arrow a : arrows) {
      if (a.to().port() != null || a.from().port() == null) continue;
      Arrow other = plain.get(a.from().node());
      if (other == null) continue;
      diagnostics.warning(
          DiagnosticCode.WEAVE_PIN_OVERRIDDEN,
          a.from().position(),
          "the pin '"
              + a.from()
              + "' into "
              + n.label()
              + " is overridden by the plain arrow '"
              + other.from()
              + " -> "
              + other.to()
              + "' at "
              + other.from().position()
              + ", which offers every output of '"
              + a.from().node()
              + "'; keep only the pinned arrow: "
              + a.from()
              + " -> "
              + a.to());
    }
  }

  /**
   * One default uniform read by several nodes of one atom, none binding it: two lights reading one
   * light position. Varyings (the mesh's data) and samplers (one texture) are shared by design and
   * not reported.
   */
  void sharedDefaults(List<ProgramNode> nodes, Set<ProgramNode> dead) {
    Map<String, List<ProgramNode>> readers = new LinkedHashMap<>();
    for (ProgramNode n : nodes) {
      if (n.role() != ProgramNode.Role.ATOM || n.treeNode() == null || dead.contains(n)) continue;
      Set<String> read = new LinkedHashSet<>();
      for (Link l : n.links()) {
        if (l.source() == LinkSource.DEFAULT_GLOBAL) read.add(l.param().defaultGlobal());
      }
      for (String id : n.atom().identifiers()) if (!n.localNames().containsKey(id)) read.add(id);
      for (String name : read) {
        Global g = library.readGlobal(n.atom(), name);
        if (g == null
            || g.kind() != GlobalKind.UNIFORM
            || g.type().isOpaque()
            || n.bindingOf(name) != null) continue;
        List<ProgramNode> list =
            readers.computeIfAbsent(n.atom().name() + "\n" + name, k -> new ArrayList<>());
        if (!list.contains(n)) list.add(n);
      }
    }
    for (Map.Entry<String, List<ProgramNode>> e : readers.entrySet()) {
      List<ProgramNode> list = e.getValue();
      if (list.size() < 2) continue;
      String global = e.getKey().substring(e.getKey().indexOf('\n') + 1);
      List<String> ids = new ArrayList<>();
      for (ProgramNode n : list) ids.add("'" + n.treeNode().id() + "'");
      ProgramNode last = list.get(list.size() - 1);
      String id = last.treeNode().id();
      String atom = quotedAtom(last.atom().name());
      String own =
          id.replace('.', '_') + Character.toUpperCase(global.charAt(0)) + global.substring(1);
      diagnostics.warning(
          DiagnosticCode.WEAVE_SHARED_DEFAULT,
          last.treeNode().position(),
          "nodes "
              + String.join(", ", ids)
              + " (each "
              + last.atom().name()
              + ") all read the one uniform '"
              + global
              + "'; bind it per node to say which: node "
              + id
              + " = "
              + atom
              + "("
              + global
              + " = "
              + own
              + "), or to share it: node "
              + id
              + " = "
              + atom
              + "("
              + global
              + " = "
              + global
              + ")");
    }
  }

  private static String quotedAtom(String name) {
    return name.matches("[A-Za-z_][A-Za-z0-9_]*") ? name : "\"" + name + "\"";
  }

  /** How a tree names an output: the node, with the return when the atom has several. */
  private static String output(Option o) {
    ProgramNode p = o.parent();
    String id = p.treeNode().id();
    return p.atom().returns().size() > 1
        ? id + "." + p.atom().returns().get(o.output()).name()
        : id;
  }

  /** The pinned arrow from an output to a param: {@code light -> specular.toLight}. */
  private static String pin(Option from, ProgramNode to, Port param) {
    return output(from) + " -> " + to.treeNode().id() + "." + param.name();
  }

  /** Where the first arrow from {@code parent} into {@code n} is written, else the node. */
  private static Position arrowPosition(ProgramNode n, ProgramNode parent, List<Arrow> arrows) {
    for (Arrow a : arrows) {
      if (a.from().node().equals(parent.treeNode().id())) return a.to().position();
    }
    return n.treeNode().position();
  }
}
