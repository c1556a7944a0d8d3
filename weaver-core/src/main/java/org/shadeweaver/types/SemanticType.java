package org.shadeweaver.types;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Map;

/**
 * A semantic type: a kind and one slot per axis of its family, each slot a code, a wildcard ({@code
 * null}) or a variable ({@code $s}, bound later by space inference or by demand). A type with
 * wildcards is the union of the concrete types it covers.
 */
public final class SemanticType {
  private final Kind kind;
  private final List<Axis> axes;
  private final List<String> slots;
  private final int hash;
  private final boolean hasVariables;
  private final String spelling;

  /** {@link #withoutVariables()}, made on first use: the weave asks for it per node and port. */
  private SemanticType wildcarded;

  SemanticType(Kind kind, List<Axis> axes, List<String> slots) {
    this.kind = kind;
    this.axes = axes;
    this.slots = Collections.unmodifiableList(new ArrayList<>(slots));
    this.hash = System.identityHashCode(kind) * 31 + this.slots.hashCode();
    boolean variables = false;
    for (String s : slots) variables |= isVariable(s);
    this.hasVariables = variables;
    this.spelling = spell();
  }

  /** {@return the kind, the first part of the type's name} */
  public Kind kind() {
    return kind;
  }

  /** {@return the axes of the kind's family, in registry order, one per slot} */
  public List<Axis> axes() {
    return axes;
  }

  /**
   * One entry per axis, in registry order: a code, {@code null} for a wildcard, or {@code $var}.
   *
   * @return the slots
   */
  public List<String> slots() {
    return slots;
  }

  /**
   * The code on the named axis, or null for a wildcard (or an axis this kind lacks).
   *
   * @param axis an axis name, such as {@code basis}
   * @return the code, or null
   */
  public String code(String axis) {
    int i = axisIndex(axis);
    return i < 0 ? null : slots.get(i);
  }

  int axisIndex(String axis) {
    for (int i = 0; i < axes.size(); i++) if (axes.get(i).name().equals(axis)) return i;
    return -1;
  }

  /**
   * {@return whether values of this type are opaque (samplers), so links substitute names instead
   * of assigning}
   */
  public boolean isOpaque() {
    return kind.isOpaque();
  }

  /**
   * {@return whether a slot holds a type variable, left for space inference or a demand to bind}
   */
  public boolean hasVariables() {
    return hasVariables;
  }

  static boolean isVariable(String slot) {
    return slot != null && slot.startsWith("$");
  }

  /**
   * The GLSL storage type ({@code vec3}, {@code samplerCube}), or null when it has none.
   *
   * @return the GLSL type name, or null
   */
  public String storage() {
    return kind.storage(slots);
  }

  /**
   * True when every value of this type is also a value of {@code other}: the kinds agree (or {@code
   * other}'s kind is its family's wildcard) and every concrete slot of {@code other} holds the same
   * code here. A variable in {@code other} accepts anything; a variable here is treated as a
   * wildcard.
   *
   * @param other the type a value is wanted at
   * @return whether a value of this type can stand there without a coercion
   */
  public boolean isCoveredBy(SemanticType other) {
    if (kind != other.kind && !(other.kind.isAny() && kind.family().equals(other.kind.family()))) {
      return false;
    }
    if (axes != other.axes && !axes.equals(other.axes)) return false;
    for (int i = 0; i < slots.size(); i++) {
      String want = other.slots.get(i);
      if (want == null || isVariable(want)) continue;
      if (!want.equals(slots.get(i))) return false;
    }
    return true;
  }

  /**
   * The variable bindings that make this type covered by {@code other}, treating this type's
   * variables as unknowns; null when no binding does. Empty when it is covered as it is.
   *
   * @param other the type a value is wanted at
   * @return the bindings, variable to code, or null
   */
  public Map<String, String> bindingsToBeCoveredBy(SemanticType other) {
    if (!hasVariables()) return isCoveredBy(other) ? Map.of() : null;
    List<String> bound = new ArrayList<>(slots);
    java.util.LinkedHashMap<String, String> bindings = new java.util.LinkedHashMap<>();
    for (int i = 0; i < slots.size(); i++) {
      String mine = slots.get(i);
      String want = other.slots.size() == slots.size() ? other.slots.get(i) : null;
      if (isVariable(mine) && want != null && !isVariable(want)) {
        String already = bindings.putIfAbsent(mine, want);
        if (already != null && !already.equals(want)) return null;
        bound.set(i, want);
      }
    }
    SemanticType candidate = new SemanticType(kind, axes, bound);
    return candidate.isCoveredBy(other) ? Map.copyOf(bindings) : null;
  }

  /**
   * This type with variables replaced by their bindings; unbound ones stay.
   *
   * @param bindings variable ({@code $s}) to code
   * @return the bound type
   */
  public SemanticType bind(Map<String, String> bindings) {
    if (bindings.isEmpty() || !hasVariables()) return this;
    List<String> out = new ArrayList<>(slots);
    for (int i = 0; i < out.size(); i++) {
      String s = out.get(i);
      if (isVariable(s) && bindings.containsKey(s)) out.set(i, bindings.get(s));
    }
    return new SemanticType(kind, axes, out);
  }

  /**
   * This type with any remaining variables turned into wildcards.
   *
   * @return a type without variables
   */
  public SemanticType withoutVariables() {
    if (!hasVariables()) return this;
    // A benign race: the result is immutable (final fields), so any thread may make it.
    SemanticType made = wildcarded;
    if (made == null) {
      List<String> out = new ArrayList<>(slots);
      for (int i = 0; i < out.size(); i++) if (isVariable(out.get(i))) out.set(i, null);
      made = new SemanticType(kind, axes, out);
      wildcarded = made;
    }
    return made;
  }

  /**
   * A copy with another kind of the same family (used when a coercion carries the dimension).
   *
   * @param other a kind of this type's family
   * @return the same slots under the other kind
   */
  public SemanticType withKind(Kind other) {
    return new SemanticType(other, axes, slots);
  }

  /**
   * A copy with one slot replaced; {@code code} null makes it a wildcard.
   *
   * @param axis the axis to change; a kind without it returns this type
   * @param code the new code, or null for a wildcard
   * @return the changed type
   */
  public SemanticType with(String axis, String code) {
    int i = axisIndex(axis);
    if (i < 0) return this;
    List<String> out = new ArrayList<>(slots);
    out.set(i, code);
    return new SemanticType(kind, axes, out);
  }

  /** Canonical spelling: the kind, then the codes in axis order, wildcards dropped. */
  @Override
  public String toString() {
    return spelling;
  }

  private String spell() {
    StringBuilder out = new StringBuilder(kind.spelling());
    boolean any = false;
    for (String s : slots) {
      if (s == null) continue;
      if (kind.isAny() && !any && kind.spelling().endsWith("_")) {
        out.append(s);
      } else {
        out.append('_').append(s);
      }
      any = true;
    }
    return out.toString();
  }

  @Override
  public boolean equals(Object o) {
    return o instanceof SemanticType t && t.kind == kind && t.slots.equals(slots);
  }

  @Override
  public int hashCode() {
    return hash;
  }
}
