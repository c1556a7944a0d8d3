package org.shadeweaver.weave;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.GlobalKind;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.program.LinkDecision;
import org.shadeweaver.program.LinkSource;
import org.shadeweaver.search.CoercionPath;
import org.shadeweaver.search.CoercionSearch;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.tree.Arrow;
import org.shadeweaver.tree.TreeNode;
import org.shadeweaver.types.SemanticType;

/**
 * Matches inputs to outputs (AST paper, section 5.3), from the terminal up in reverse topological
 * order. For each input the candidates are the outputs of the node's parents and the coercion
 * products already made from them; the best candidate has the best coercion path (in the search's
 * order), then is a parent this node has not linked yet, then the earliest parent, output and
 * product. Without a candidate the param's default global is linked (coerced if needed), else a new
 * uniform is introduced, so matching always succeeds. Inserted coercions become nodes whose
 * products stay available to later inputs. A tree node's bindings rename the globals it reads or
 * make them constants. A node no matched node reads is left out; in the fragment stage each node's
 * decisions go to {@link Ambiguity}, which reports the links the tree left implicit.
 */
public final class InputMatcher {
  private final AtomLibrary library;
  private final CoercionSearch search;
  private final NameAllocator names;
  private final Diagnostics diagnostics;
  private final java.util.function.Function<Global, SemanticType> readType;
  private final Map<String, List<Arrow>> incoming = new HashMap<>();
  private final Map<String, ProgramNode> byTreeId = new HashMap<>();
  private final Map<String, Value> globals = new LinkedHashMap<>();
  private final List<ProgramNode> coercions = new ArrayList<>();
  private final Map<String, Instance> instances = new HashMap<>();
  private final Map<String, Derivation> derivations = new LinkedHashMap<>();
  private final List<LinkDecision> linkDecisions = new ArrayList<>();
  private final boolean hoistUniforms;
  private final org.shadeweaver.space.LocalFrame frame;
  private final boolean reportAmbiguity;
  private final Ambiguity ambiguity;
  private int nextId;

  InputMatcher(
      AtomLibrary library,
      CoercionSearch search,
      NameAllocator names,
      java.util.function.Function<Global, SemanticType> readType,
      boolean hoistUniforms,
      boolean reportAmbiguity,
      org.shadeweaver.space.LocalFrame frame,
      Diagnostics diagnostics) {
    this.frame = frame;
    this.reportAmbiguity = reportAmbiguity;
    this.ambiguity = new Ambiguity(library, diagnostics);
    this.hoistUniforms = hoistUniforms;
    this.library = library;
    this.readType = readType;
    this.search = search;
    this.names = names;
    this.diagnostics = diagnostics;
  }

  /** What matching made: the coercion nodes (creation order) and the global values it linked. */
  record Matched(
      List<ProgramNode> coercions,
      Map<String, Value> globals,
      Map<String, Instance> instances,
      Map<String, Derivation> derivations,
      Set<ProgramNode> dead) {}

  /** A space-free global taken in one space: the declared name and the bindings used. */
  record Instance(String base, Map<String, String> bindings) {}

  /**
   * Links every input of {@code nodes} (tree nodes in topological order, the terminal last) and
   * returns the coercion nodes it inserted. {@code firstCoercionId} numbers them.
   */
  Matched match(List<Arrow> arrows, List<ProgramNode> nodes, int firstCoercionId) {
    nextId = firstCoercionId;
    for (ProgramNode n : nodes) {
      if (n.treeNode() != null) byTreeId.put(n.treeNode().id(), n);
    }
    for (Arrow a : arrows) incoming.computeIfAbsent(a.to().node(), k -> new ArrayList<>()).add(a);
    ProgramNode terminal = nodes.get(nodes.size() - 1);
    // From the terminal up, every consumer of a node is matched before it, so a node that no
    // live node reads is known dead when its turn comes: it is not matched, nor emitted.
    Set<ProgramNode> live = java.util.Collections.newSetFromMap(new java.util.IdentityHashMap<>());
    Set<ProgramNode> dead = new LinkedHashSet<>();
    live.add(terminal);
    List<Ambiguity.Unused> unused = new ArrayList<>();
    for (int i = nodes.size() - 1; i >= 0; i--) {
      ProgramNode n = nodes.get(i);
      if (!live.contains(n) && n.treeNode() != null && !n.writesGlobals()) {
        dead.add(n);
        continue;
      }
      Set<ProgramNode> linkedParents = new LinkedHashSet<>();
      List<Ambiguity.Decision> decisions = new ArrayList<>();
      for (Port param : n.atom().params()) {
        if (n == terminal) {
          matchTerminal(n, param, nodes.get(nodes.size() - 2));
        } else {
          decisions.add(matchInput(n, param, linkedParents));
        }
      }
      for (Link l : n.links()) {
        if (l.value().root().producer() != null) live.add(l.value().root().producer());
      }
      if (reportAmbiguity && n != terminal) {
        ambiguity.node(
            n, decisions, incoming.getOrDefault(n.treeNode().id(), List.of()), byTreeId, unused);
      }
    }
    if (reportAmbiguity) {
      ambiguity.unusedParents(unused, dead);
      ambiguity.sharedDefaults(nodes, dead);
    }
    return new Matched(coercions, globals, instances, derivations, dead);
  }

  /** How each input was linked and why, in matching order (for {@code weaver explain}). */
  List<LinkDecision> decisions() {
    return List.copyOf(linkDecisions);
  }

  /** A candidate value with its path, ranked as the class comment says. */
  private record Choice(
      Value value,
      CoercionPath path,
      Map<String, String> bindings,
      ProgramNode parent,
      boolean parentUsed,
      int parentIndex,
      int outputIndex,
      int productIndex) {}

  private int compare(Choice a, Choice b) {
    int byOrder =
        search.order().compare(a.path.length(), a.path.cost(), b.path.length(), b.path.cost());
    if (byOrder != 0) return byOrder;
    if (a.parentUsed != b.parentUsed) return a.parentUsed ? 1 : -1;
    if (a.parentIndex != b.parentIndex) return Integer.compare(a.parentIndex, b.parentIndex);
    if (a.outputIndex != b.outputIndex) return Integer.compare(a.outputIndex, b.outputIndex);
    if (a.productIndex != b.productIndex) return Integer.compare(a.productIndex, b.productIndex);
    return search.compare(a.path, b.path);
  }

  private Ambiguity.Decision matchInput(
      ProgramNode node, Port param, Set<ProgramNode> linkedParents) {
    SemanticType target = node.typeOf(param);
    List<Arrow> arrows = incoming.getOrDefault(node.treeNode().id(), List.of());
    List<Arrow> pinned = new ArrayList<>();
    for (Arrow a : arrows) if (param.name().equals(a.to().port())) pinned.add(a);
    List<Arrow> usable = new ArrayList<>();
    if (pinned.isEmpty()) {
      for (Arrow a : arrows) if (a.to().port() == null) usable.add(a);
    } else {
      usable = pinned;
    }
    Choice best = null;
    List<Choice> options = new ArrayList<>();
    List<LinkDecision.Candidate> unreachable = new ArrayList<>();
    Map<ProgramNode, Set<String>> parents = parentsOf(usable);
    int parentIndex = 0;
    for (Map.Entry<ProgramNode, Set<String>> e : parents.entrySet()) {
      ProgramNode parent = e.getKey();
      boolean used = linkedParents.contains(parent);
      for (int o = 0; o < parent.outputs().size(); o++) {
        if (e.getValue() != null && !e.getValue().contains(parent.atom().returns().get(o).name()))
          continue;
        Choice c = candidates(parent.outputs().get(o), target, parent, used, parentIndex, o);
        note(c, parent, o, options, unreachable);
        best = better(best, c);
      }
      parentIndex++;
    }
    if (best != null) {
      decide(node, param, target, LinkSource.PARENT, best, options, unreachable, null);
      link(node, param, best, LinkSource.PARENT);
      linkedParents.add(best.parent);
      List<Ambiguity.Option> ties = new ArrayList<>();
      List<Ambiguity.Option> all = new ArrayList<>();
      for (Choice c : options) {
        Ambiguity.Option o = new Ambiguity.Option(c.parent, c.outputIndex);
        all.add(o);
        if (c.parent == best.parent && c.outputIndex == best.outputIndex) continue;
        if (c.parentUsed == best.parentUsed
            && search
                    .order()
                    .compare(c.path.length(), c.path.cost(), best.path.length(), best.path.cost())
                == 0) ties.add(o);
      }
      return new Ambiguity.Decision(
          param,
          new Ambiguity.Option(best.parent, best.outputIndex),
          ties,
          all,
          !pinned.isEmpty(),
          reportAmbiguity ? fittingDefault(node, param, target) : null);
    }
    Ambiguity.Decision none =
        new Ambiguity.Decision(param, null, List.of(), List.of(), !pinned.isEmpty(), null);
    if (!pinned.isEmpty()) {
      Arrow a = pinned.get(0);
      diagnostics.error(
          DiagnosticCode.WEAVE_PIN_UNSATISFIED,
          a.to().position(),
          "no output of '"
              + a.from()
              + "' can be coerced to param '"
              + param.name()
              + "' ("
              + target
              + ") of "
              + node.label()
              + " in "
              + CoercionSearch.MAX_DEPTH
              + " steps");
      return none;
    }
    if (isBoundToConstant(node, param)) {
      TreeNode.Binding b = node.bindingOf(param.defaultGlobal());
      Global g = defaultGlobal(node, param);
      Value literal =
          globals.computeIfAbsent(
              ProgramNode.literal(b.constant()) + " " + g.type(),
              k -> Value.ofLiteral(ProgramNode.literal(b.constant()), g.type()));
      Choice viaConstant = candidates(literal, target, null, false, 0, 0);
      if (viaConstant != null) {
        decide(
            node,
            param,
            target,
            LinkSource.CONSTANT,
            viaConstant,
            options,
            unreachable,
            "the tree binds the param's default global '"
                + param.defaultGlobal()
                + "' to the constant "
                + b.constant());
        link(node, param, viaConstant, LinkSource.CONSTANT);
        return none;
      }
    }
    if (linkedFrameConstant(node, param, target, options, unreachable)) return none;
    if (param.defaultGlobal() != null) {
      Global g = instance(defaultGlobal(node, param), node.bindings());
      Value gv = globalValue(g, false);
      Choice viaDefault = candidates(gv, target, null, false, 0, 0);
      if (viaDefault != null
          && hoistUniforms
          && g.kind() == GlobalKind.UNIFORM
          && !viaDefault.path.steps().isEmpty()
          && viaDefault.value.source() == null
          && isHostComputable(viaDefault.path)) {
        viaDefault = hoisted(g, viaDefault.path);
      }
      if (viaDefault != null) {
        decide(
            node,
            param,
            target,
            LinkSource.DEFAULT_GLOBAL,
            viaDefault,
            options,
            unreachable,
            (parents.isEmpty() ? "no parent feeds it" : "no parent output reaches " + target)
                + "; the param's default global '"
                + g.name()
                + "' does"
                + (viaDefault.value.global() == null || viaDefault.value.name().equals(g.name())
                    ? ""
                    : ", as '" + viaDefault.value.name() + "' computed on the host"));
        link(node, param, viaDefault, LinkSource.DEFAULT_GLOBAL);
        return none;
      }
    }
    introduceUniform(node, param, target, unreachable);
    return none;
  }

  /**
   * Links a param whose default is a basis vector of the tangent frame, in tangent space with the
   * frame declared orthonormal, to that vector's constant coordinates ({@link
   * org.shadeweaver.space.LocalFrame}): nothing is interpolated, transformed or renormalized, and a
   * dot product with it folds to a component. True when it did.
   */
  private boolean linkedFrameConstant(
      ProgramNode node,
      Port param,
      SemanticType target,
      List<Choice> options,
      List<LinkDecision.Candidate> unreachable) {
    Global declared = defaultGlobal(node, param);
    if (frame == null || declared == null || declared.kind() != GlobalKind.VARYING) return false;
    String space = declared.type().bind(node.bindings()).code("basis");
    if (!frame.isConstant(declared, space)) return false;
    SemanticType type = org.shadeweaver.space.LocalFrame.constantType(declared);
    String text = org.shadeweaver.space.LocalFrame.FRAME_NORMAL_IN_TANGENT_SPACE;
    Value literal = globals.computeIfAbsent(text + " " + type, k -> Value.ofLiteral(text, type));
    Choice c = candidates(literal, target, null, false, 0, 0);
    if (c == null) return false;
    decide(
        node,
        param,
        target,
        LinkSource.CONSTANT,
        c,
        options,
        unreachable,
        "'"
            + declared.name()
            + "' in tangent space is the frame's own normal, the constant "
            + text
            + " (T2O declared unitary; space-free paper, section 2.4)");
    link(node, param, c, LinkSource.CONSTANT);
    return true;
  }

  /**
   * The global a param defaults to, as the node reads it: renamed when the tree binds it ({@code
   * node fill = LightVector(lightPos_w = fillPos)} reads {@code fillPos}); null without a default.
   */
  private Global defaultGlobal(ProgramNode node, Port param) {
    if (param.defaultGlobal() == null) return null;
    Global g = node.atom().global(param.defaultGlobal());
    if (g == null) g = library.global(param.defaultGlobal());
    TreeNode.Binding b = node.bindingOf(param.defaultGlobal());
    if (g == null || b == null || b.name() == null) return g;
    Global other = library.global(b.name());
    return other != null ? other : new Global(b.name(), g.kind(), g.type(), g.doc(), b.position());
  }

  private static boolean isBoundToConstant(ProgramNode node, Port param) {
    if (param.defaultGlobal() == null) return false;
    TreeNode.Binding b = node.bindingOf(param.defaultGlobal());
    return b != null && b.constant() != null;
  }

  /**
   * The name of the param's default global (or its binding) when it would fit the param, else null:
   * what the param would read without a parent, for the warnings.
   */
  private String fittingDefault(ProgramNode node, Port param, SemanticType target) {
    Global g = defaultGlobal(node, param);
    if (g == null || param.type().isOpaque()) return null;
    if (isBoundToConstant(node, param)) return node.bindingOf(param.defaultGlobal()).toString();
    Global read = instance(g, node.bindings());
    Value known = globals.get(read.name());
    Value v = known != null ? known : Value.ofGlobal(read, false, readType);
    return candidates(v, target, null, false, 0, 0) != null ? g.name() : null;
  }

  private Map<ProgramNode, Set<String>> parentsOf(List<Arrow> arrows) {
    Map<ProgramNode, Set<String>> parents = new LinkedHashMap<>();
    for (Arrow a : arrows) {
      ProgramNode p = byTreeId.get(a.from().node());
      if (p == null) continue;
      if (a.from().port() == null) {
        parents.put(p, null);
      } else if (!parents.containsKey(p) || parents.get(p) != null) {
        parents.computeIfAbsent(p, k -> new LinkedHashSet<>()).add(a.from().port());
      }
    }
    return parents;
  }

  /** The best of a value and the products derived from it, or null when none can reach. */
  private Choice candidates(
      Value value,
      SemanticType target,
      ProgramNode parent,
      boolean used,
      int parentIndex,
      int outputIndex) {
    Choice best = better(null, consider(value, target, parent, used, parentIndex, outputIndex, 0));
    List<Value> products = value.products();
    for (int k = 0; k < products.size(); k++) {
      best =
          better(
              best,
              consider(products.get(k), target, parent, used, parentIndex, outputIndex, k + 1));
    }
    return best;
  }

  private Choice consider(
      Value value,
      SemanticType target,
      ProgramNode parent,
      boolean used,
      int parentIndex,
      int outputIndex,
      int productIndex) {
    if (value.type().hasVariables()) {
      Map<String, String> bindings = value.type().bindingsToBeCoveredBy(target);
      if (bindings != null) {
        return new Choice(
            value,
            new CoercionPath(value.type(), List.of(), 0),
            bindings,
            parent,
            used,
            parentIndex,
            outputIndex,
            productIndex);
      }
    }
    Optional<CoercionPath> path = search.find(value.type(), target);
    return path.map(
            p ->
                new Choice(
                    value, p, Map.of(), parent, used, parentIndex, outputIndex, productIndex))
        .orElse(null);
  }

  private Choice better(Choice a, Choice b) {
    if (a == null) return b;
    if (b == null) return a;
    return compare(b, a) < 0 ? b : a;
  }

  private void link(ProgramNode node, Port param, Choice choice, LinkSource source) {
    Value v = choice.value;
    if (!choice.bindings.isEmpty() && v.producer() != null) {
      choice.bindings.forEach(v.producer()::bind);
    }
    for (CoercionPath.Step step : choice.path.steps()) {
      Value existing = v.productOf(step.coercion());
      v = existing != null ? existing : insertCoercion(v, step);
    }
    if (param.type().isOpaque()) node.setLocalName(param.name(), v.name());
    node.addLink(new Link(param, v, source));
    bindFrom(node, param, v.type());
  }

  /** Binds the node's type variables in {@code param} to the codes of the value it now reads. */
  private static void bindFrom(ProgramNode node, Port param, SemanticType linked) {
    SemanticType declared = param.type();
    if (!declared.hasVariables() || linked.axes().size() != declared.axes().size()) return;
    for (int i = 0; i < declared.slots().size(); i++) {
      String slot = declared.slots().get(i);
      String code = linked.slots().get(i);
      if (slot != null && slot.startsWith("$") && code != null && !code.startsWith("$")) {
        node.bind(slot, code);
      }
    }
  }

  private Value insertCoercion(Value from, CoercionPath.Step step) {
    Atom atom = step.coercion();
    ProgramNode c = new ProgramNode(nextId++, ProgramNode.Role.COERCION, atom, null, List.of());
    Renamer.nameNode(c, names, Map.of());
    Port in = atom.params().get(0);
    Port out = atom.returns().get(0);
    c.setStep(step);
    c.setType(in, from.type());
    c.setType(out, step.result());
    c.addLink(new Link(in, from, LinkSource.PARENT));
    Value product = from.derive(atom, c, out.name(), step.result());
    c.addOutput(product);
    coercions.add(c);
    return product;
  }

  /**
   * Work on a uniform alone runs once per model, on the host (space-free paper, section 2.3): the
   * coercion path becomes a derived uniform of the path's result type, which the application
   * computes ({@code lightPos_w} taken to object space is {@code lightPos_o}), listed with its
   * derivation in the interface. The same derivation is made once however many inputs need it.
   */
  private Choice hoisted(Global source, CoercionPath path) {
    SemanticType type = path.result();
    String name = derivedName(source, type);
    Value existing = globals.get(name);
    if (existing == null) {
      List<String> steps = new ArrayList<>();
      for (CoercionPath.Step s : path.steps()) steps.add(s.coercion().name());
      Global derived =
          new Global(
              name,
              GlobalKind.UNIFORM,
              type,
              source.name() + " through " + String.join(", ", steps) + ", computed on the host",
              source.position());
      derivations.put(name, new Derivation(source.name(), source.type(), steps, path.cost()));
      names.claim(name);
      existing = globalValue(derived, false);
    }
    return new Choice(
        existing, new CoercionPath(type, List.of(), 0), Map.of(), null, false, 0, 0, 0);
  }

  /**
   * True when no step of the path reads a global that varies over the mesh (a tangent frame).
   *
   * @param path a coercion path
   * @return whether the host can compute it once per model
   */
  public static boolean isHostComputable(CoercionPath path) {
    for (CoercionPath.Step s : path.steps()) {
      for (Global g : s.coercion().globals()) if (g.kind() != GlobalKind.UNIFORM) return false;
    }
    return true;
  }

  /** {@code lightPos_w} in object space is {@code lightPos_o}; otherwise a suffix is added. */
  private String derivedName(Global source, SemanticType type) {
    String from = source.type().code("basis");
    String to = type.code("basis");
    String base = source.name();
    String suffix = to != null ? to.toLowerCase(java.util.Locale.ROOT) : "host";
    if (from != null && base.endsWith("_" + from.toLowerCase(java.util.Locale.ROOT))) {
      base = base.substring(0, base.length() - 2);
    }
    String name = base + "_" + suffix;
    Global clash = library.global(name);
    if (clash != null && !clash.type().equals(type)
        || clash == null && !names.isFree(name) && !globals.containsKey(name)) {
      name = names.newName(name + "_host", "", false, Set.of());
    }
    return name;
  }

  /** A derived uniform: the uniform it comes from, the coercions applied, their total cost. */
  record Derivation(String source, SemanticType sourceType, List<String> coercions, int cost) {}

  /**
   * A global whose type has variables (a space-free varying), taken in the space the node's
   * bindings give: {@code surfaceNormal} in eye space is the varying {@code surfaceNormal_e}.
   * Unbound variables leave the global as declared.
   */
  private Global instance(Global g, Map<String, String> bindings) {
    if (!g.type().hasVariables()) return g;
    SemanticType bound = g.type().bind(bindings);
    if (bound.hasVariables()) return g;
    Map<String, String> used = new java.util.TreeMap<>();
    StringBuilder name = new StringBuilder(g.name());
    for (String slot : g.type().slots()) {
      if (slot != null && slot.startsWith("$")) {
        used.put(slot, bindings.get(slot));
        name.append('_').append(bindings.get(slot).toLowerCase(java.util.Locale.ROOT));
      }
    }
    instances.putIfAbsent(name.toString(), new Instance(g.name(), used));
    return new Global(name.toString(), g.kind(), bound, g.doc(), g.position());
  }

  private Value globalValue(Global g, boolean introduced) {
    return globals.computeIfAbsent(g.name(), k -> Value.ofGlobal(g, introduced, readType));
  }

  private void introduceUniform(
      ProgramNode node, Port param, SemanticType target, List<LinkDecision.Candidate> unreachable) {
    SemanticType type = target.withoutVariables();
    if (type.storage() == null) {
      diagnostics.error(
          DiagnosticCode.WEAVE_UNLINKABLE,
          node.treeNode().position(),
          "nothing feeds param '"
              + param.name()
              + "' of "
              + node.label()
              + ", and its type "
              + type
              + " has no GLSL"
              + " storage type for a new uniform; add an arrow from a node that makes one");
      return;
    }
    Value existing = globals.get(param.name());
    String why =
        "no parent output"
            + (param.defaultGlobal() == null ? "" : " or default global")
            + " reaches "
            + type;
    if (existing != null && existing.isIntroduced() && existing.type().equals(type)) {
      Choice shared =
          new Choice(
              existing, new CoercionPath(type, List.of(), 0), Map.of(), null, false, 0, 0, 0);
      decide(
          node,
          param,
          target,
          LinkSource.NEW_UNIFORM,
          shared,
          List.of(),
          unreachable,
          why + "; shares the uniform introduced for another param of that name");
      link(node, param, shared, LinkSource.NEW_UNIFORM);
      return;
    }
    String name = param.name();
    if (node.localName(name).equals(name)) {
      // The param kept its own name; the uniform takes it, and the local gets the node id.
      node.setLocalName(
          name, names.newName(name, String.valueOf(node.id()), false, node.atom().identifiers()));
    } else if (!names.isFree(name)) {
      name = names.newName(name, String.valueOf(node.id()), false, Set.of());
    }
    names.claim(name);
    Global uniform =
        new Global(
            name,
            GlobalKind.UNIFORM,
            type,
            "introduced for param '" + param.name() + "' of " + node.label(),
            param.position());
    Value value = globalValue(uniform, true);
    diagnostics.warning(
        DiagnosticCode.WEAVE_NEW_UNIFORM,
        node.treeNode().position(),
        "no parent output"
            + (param.defaultGlobal() == null ? "" : " or default global")
            + " fits param '"
            + param.name()
            + "' ("
            + type
            + ") of "
            + node.label()
            + "; introduced uniform '"
            + name
            + "'");
    Choice fresh =
        new Choice(value, new CoercionPath(type, List.of(), 0), Map.of(), null, false, 0, 0, 0);
    decide(
        node,
        param,
        target,
        LinkSource.NEW_UNIFORM,
        fresh,
        List.of(),
        unreachable,
        why + "; introduced uniform '" + name + "'");
    link(node, param, fresh, LinkSource.NEW_UNIFORM);
  }

  private void matchTerminal(ProgramNode terminal, Port param, ProgramNode output) {
    Choice best = null;
    List<Choice> reached = new ArrayList<>();
    List<LinkDecision.Candidate> unreachable = new ArrayList<>();
    for (int o = 0; o < output.outputs().size(); o++) {
      Choice c = candidates(output.outputs().get(o), param.type(), output, false, 0, o);
      note(c, output, o, reached, unreachable);
      best = better(best, c);
    }
    if (best == null && terminal.atom().stage() == org.shadeweaver.atoms.Stage.FRAGMENT) {
      best = preview(output, param.type(), reached, unreachable);
    }
    if (best == null) {
      diagnostics.error(
          DiagnosticCode.WEAVE_NO_COLOR,
          output.treeNode().position(),
          "the output "
              + output.label()
              + " makes nothing that converts to a pixel color ("
              + param.type()
              + ") or has a preview (a scalar, texture coordinate, normal or direction)");
      return;
    }
    decide(terminal, param, param.type(), LinkSource.PARENT, best, reached, unreachable, null);
    link(terminal, param, best, LinkSource.PARENT);
  }

  /**
   * The preview atoms, in the order ties prefer: an output that is no colour reaches the pixel
   * through one of them ({@code weaver render --node}, a tree's {@code output} on any node).
   */
  public static final List<String> PREVIEW_ATOMS =
      List.of("PreviewScalar", "PreviewTexCoord", "PreviewNormal", "PreviewDirection");

  /**
   * The best way to show an output that converts to no colour: coerced to a preview atom's param
   * (the shortest path in the search's order, then the earlier output and preview atom), the
   * preview atom then taken as the path's last step. Null when no output reaches any of them.
   */
  private Choice preview(
      ProgramNode output,
      SemanticType color,
      List<Choice> reached,
      List<LinkDecision.Candidate> unreachable) {
    Choice best = null;
    for (String name : PREVIEW_ATOMS) {
      Atom atom = library.atom(name);
      if (atom == null
          || atom.params().size() != 1
          || atom.returns().size() != 1
          || !atom.returns().get(0).type().isCoveredBy(color)) continue;
      for (int o = 0; o < output.outputs().size(); o++) {
        Choice c =
            candidates(output.outputs().get(o), atom.params().get(0).type(), output, false, 0, o);
        if (c == null) continue;
        List<CoercionPath.Step> steps = new ArrayList<>(c.path.steps());
        steps.add(new CoercionPath.Step(atom, atom.returns().get(0).type(), 1));
        CoercionPath path = new CoercionPath(c.path.from(), steps, c.path.cost() + 1);
        best =
            better(
                best, new Choice(c.value, path, c.bindings, output, false, 0, o, c.productIndex));
      }
    }
    if (best != null) {
      reached.add(best);
      unreachable.clear();
    }
    return best;
  }

  /** Keeps a parent output's best candidate, or notes that it cannot reach the param. */
  private static void note(
      Choice c,
      ProgramNode parent,
      int output,
      List<Choice> reached,
      List<LinkDecision.Candidate> unreachable) {
    if (c != null) {
      reached.add(c);
      return;
    }
    Value v = parent.outputs().get(output);
    unreachable.add(
        new LinkDecision.Candidate(
            treeIdOf(parent), parent.atom().returns().get(output).name(), v.type(), List.of(), 0));
  }

  /**
   * Records how an input was linked: the winner, the best candidate of another parent output and
   * why it lost ({@code reason} given when no parent output won).
   */
  private void decide(
      ProgramNode node,
      Port param,
      SemanticType target,
      LinkSource source,
      Choice chosen,
      List<Choice> reached,
      List<LinkDecision.Candidate> unreachable,
      String reason) {
    Choice runnerUp = null;
    for (Choice c : reached) {
      if (c.parent == chosen.parent && c.outputIndex == chosen.outputIndex) continue;
      runnerUp = better(runnerUp, c);
    }
    if (reason == null) {
      reason =
          runnerUp == null
              ? "the only parent output that reaches " + target
              : whyLost(chosen, runnerUp);
    }
    linkDecisions.add(
        new LinkDecision(
            node.id(),
            param.name(),
            target,
            source,
            candidate(chosen),
            runnerUp == null ? null : candidate(runnerUp),
            reason,
            unreachable));
  }

  /** Why {@code loser} ranks after {@code winner}, in the order {@link #compare} ranks them. */
  private String whyLost(Choice winner, Choice loser) {
    int ws = winner.path.length(), wc = winner.path.cost();
    int ls = loser.path.length(), lc = loser.path.cost();
    if (search.order().compare(ws, wc, ls, lc) != 0) {
      boolean bySteps =
          search.order() == org.shadeweaver.search.SearchOrder.PAPER ? ws != ls : wc == lc;
      return bySteps
          ? "a longer coercion path (" + ls + " steps against " + ws + ")"
          : "a costlier coercion path (cost " + lc + " against " + wc + ")";
    }
    if (winner.parentUsed != loser.parentUsed) {
      return "its node already feeds another input of this node";
    }
    if (winner.parentIndex != loser.parentIndex) {
      return "an equally good path from a later parent: only the order of the arrows decided";
    }
    if (winner.outputIndex != loser.outputIndex) {
      return "an equally good path from a later output: only the declaration order decided";
    }
    return "an equally good path: the coercion library's order decided";
  }

  /** A choice as a record: the root value it comes from and every coercion to the param's type. */
  private static LinkDecision.Candidate candidate(Choice c) {
    List<LinkDecision.Step> steps = new ArrayList<>();
    Value v = c.value;
    while (v.source() != null) {
      CoercionPath.Step s = v.producer().step();
      steps.add(
          0, new LinkDecision.Step(s.coercion().name(), v.source().type(), s.result(), s.cost()));
      v = v.source();
    }
    SemanticType from = c.value.type();
    for (CoercionPath.Step s : c.path.steps()) {
      steps.add(new LinkDecision.Step(s.coercion().name(), from, s.result(), s.cost()));
      from = s.result();
    }
    int cost = 0;
    for (LinkDecision.Step s : steps) cost += s.cost();
    Value root = c.value.root();
    if (root.global() != null) {
      return new LinkDecision.Candidate(null, root.global().name(), root.type(), steps, cost);
    }
    if (root.producer() == null) {
      return new LinkDecision.Candidate(null, root.name(), root.type(), steps, cost);
    }
    return new LinkDecision.Candidate(
        treeIdOf(root.producer()), root.port(), root.type(), steps, cost);
  }

  private static String treeIdOf(ProgramNode n) {
    return n.treeNode() == null ? null : n.treeNode().id();
  }
}
