package org.shadeweaver.space;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.program.WovenNode;
import org.shadeweaver.program.WovenProgram;
import org.shadeweaver.types.SemanticType;

/**
 * What the application says about its spaces (space-free paper, sections 2.1 and 3, Table 1): the
 * spaces a computation may run in (tangent, object, world, eye), the space the picture is seen in
 * (eye: "the colour as the viewer sees it"), and which transforms are unitary (a rigid model
 * matrix, a rigid view, an orthonormal tangent frame). Which transforms exist is the coercion
 * library's business; unitarity is declared, never assumed: the default is the safe one, nothing
 * unitary, so metric work (dot products, normalization) happens in eye space.
 *
 * @param unitary transform codes such as {@code O2W}; a transform is unitary with its inverse
 */
public record SpaceModel(Set<String> unitary) {
  /** The spaces a space-free computation may be placed in, in the order ties prefer. */
  public static final List<String> SPACES = List.of("E", "W", "O", "T");

  /** Where the viewer measures angles and lengths. */
  public static final String REFERENCE = "E";

  /**
   * Adds each transform's inverse, which is unitary with it; rejects codes that are not transforms.
   *
   * @param unitary transform codes such as {@code O2W}
   */
  public SpaceModel {
    Set<String> both = new TreeSet<>();
    for (String t : unitary) {
      if (!isTransform(t)) throw new IllegalArgumentException("not a transform code: " + t);
      both.add(t);
      both.add(t.substring(2) + "2" + t.substring(0, 1));
    }
    unitary = Set.copyOf(both);
  }

  /**
   * Nothing unitary: the default.
   *
   * @return a model in which only eye space has the viewer's metric
   */
  public static SpaceModel safe() {
    return new SpaceModel(Set.of());
  }

  /**
   * True for a code {@code X2Y} with X and Y two different spaces of {@link #SPACES}.
   *
   * @param code any code
   * @return whether it is a transform between two spaces
   */
  public static boolean isTransform(String code) {
    return code.length() == 3
        && code.charAt(1) == '2'
        && SPACES.contains(code.substring(0, 1))
        && SPACES.contains(code.substring(2))
        && code.charAt(0) != code.charAt(2);
  }

  /**
   * {@return whether the transform from one space to another was declared unitary}
   *
   * @param from the space transformed from, such as {@code O}
   * @param to the space transformed to, such as {@code W}
   */
  public boolean isUnitary(String from, String to) {
    return unitary.contains(from + "2" + to);
  }

  /**
   * The spaces with the viewer's metric: eye space and every space joined to it by a chain of
   * unitary transforms. Metric-dependent work may run in any of them and nowhere else.
   *
   * @return the metric spaces, eye space first
   */
  public Set<String> metricSpaces() {
    Set<String> out = new LinkedHashSet<>();
    Deque<String> work = new ArrayDeque<>(List.of(REFERENCE));
    out.add(REFERENCE);
    while (!work.isEmpty()) {
      String s = work.poll();
      for (String t : SPACES) {
        if (!out.contains(t) && isUnitary(s, t)) {
          out.add(t);
          work.add(t);
        }
      }
    }
    return out;
  }

  /**
   * The unitary transforms on the chains that join {@code space} to eye space (for the header).
   *
   * @param space a basis code
   * @return transform codes such as {@code O2W}, sorted; none for eye space
   */
  public Set<String> assumptionsFor(String space) {
    Set<String> used = new TreeSet<>();
    if (space.equals(REFERENCE)) return used;
    // Breadth-first from the reference, remembering the edge that reached each space.
    java.util.Map<String, String> via = new java.util.HashMap<>();
    Deque<String> work = new ArrayDeque<>(List.of(REFERENCE));
    via.put(REFERENCE, null);
    while (!work.isEmpty()) {
      String s = work.poll();
      for (String t : SPACES) {
        if (!via.containsKey(t) && isUnitary(s, t)) {
          via.put(t, s);
          work.add(t);
        }
      }
    }
    for (String t = space; via.get(t) != null; t = via.get(t)) {
      String from = via.get(t);
      used.add(canonical(t, from));
    }
    return used;
  }

  /** A transform named the way an application declares it: inward first (O2W, W2E, T2O). */
  private static String canonical(String a, String b) {
    int ia = SPACES.indexOf(a);
    int ib = SPACES.indexOf(b);
    return ia > ib ? a + "2" + b : b + "2" + a;
  }

  /**
   * True when a basis-change coercion keeps a unit vector unit: its transform is unitary (a normal
   * goes by the inverse transpose, which for a unitary matrix is the matrix itself).
   *
   * @param coercion a coercion atom
   * @return whether it keeps the length axis
   */
  public boolean keepsLength(Atom coercion) {
    if (coercion.params().size() != 1 || coercion.returns().size() != 1) return false;
    String from = basis(coercion.params().get(0).type());
    String to = basis(coercion.returns().get(0).type());
    return from != null && to != null && !from.equals(to) && isUnitary(from, to);
  }

  /**
   * The unitary transforms a woven stage's coercions rely on (for the header): each basis change by
   * a declared unitary transform that keeps a unit vector unit (no renormalization after it) or
   * takes a normal by the matrix itself (an {@link AtomLibrary#UNITARY_VARIANT} coercion).
   *
   * @param program a woven stage, or null
   * @return transform codes such as {@code O2W}, sorted
   */
  public Set<String> assumptionsOf(WovenProgram program) {
    Set<String> used = new TreeSet<>();
    if (program == null) return used;
    String unitaryForm = AtomLibrary.VARIANT + AtomLibrary.UNITARY_VARIANT;
    for (WovenNode n : program.nodes()) {
      WovenNode.Coercion c = n.coercion();
      if (c == null) continue;
      String from = basis(c.from());
      String to = basis(c.to());
      if (from == null || to == null || from.equals(to) || !isUnitary(from, to)) continue;
      if (n.atomName().endsWith(unitaryForm) || "U".equals(c.to().code("length")))
        used.add(canonical(from, to));
    }
    return used;
  }

  private static String basis(SemanticType t) {
    return t.axes().stream().anyMatch(a -> a.name().equals("basis")) ? t.code("basis") : null;
  }

  @Override
  public String toString() {
    return unitary.isEmpty() ? "nothing unitary" : String.join(",", new TreeSet<>(unitary));
  }
}
