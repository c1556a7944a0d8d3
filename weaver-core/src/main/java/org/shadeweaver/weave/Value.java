package org.shadeweaver.weave;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.GlobalKind;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.program.Frequency;
import org.shadeweaver.types.SemanticType;
import org.shadeweaver.types.TypeRegistry;

/**
 * Something an input can link to: a node's return, a global (declared by an atom or introduced for
 * an unlinked input), or a coercion product derived from one of those. Products are kept with their
 * root so that later inputs reuse them instead of coercing again.
 */
final class Value {
  private final ProgramNode producer;
  private final String port;
  private final Global global;
  private final boolean introduced;
  private final Value source;
  private final Value root;
  private final String literal;
  private final List<Value> products = new ArrayList<>();
  private final Map<Atom, Value> byCoercion = new HashMap<>();
  private SemanticType type;

  private Value(
      ProgramNode producer,
      String port,
      Global global,
      boolean introduced,
      Value source,
      SemanticType type) {
    this(producer, port, global, introduced, source, type, null);
  }

  private Value(
      ProgramNode producer,
      String port,
      Global global,
      boolean introduced,
      Value source,
      SemanticType type,
      String literal) {
    this.literal = literal;
    this.producer = producer;
    this.port = port;
    this.global = global;
    this.introduced = introduced;
    this.source = source;
    this.root = source == null ? this : source.root;
    this.type = type;
  }

  static Value ofReturn(ProgramNode producer, String port, SemanticType type) {
    return new Value(producer, port, null, false, null, type);
  }

  /** A constant a tree binds a node's global to, as GLSL ({@code vec3(1.0, 0.8, 0.6)}). */
  static Value ofLiteral(String glsl, SemanticType type) {
    return new Value(null, null, null, false, null, type, glsl);
  }

  /** True for a constant of a node's binding. */
  boolean isLiteral() {
    return literal != null;
  }

  /** A global with the type its stage reads it at (see {@link #readType}). */
  static Value ofGlobal(
      Global global,
      boolean introduced,
      java.util.function.Function<Global, SemanticType> readType) {
    return new Value(null, null, global, introduced, null, readType.apply(global));
  }

  /**
   * The type a stage reads a global at. A varying read by the fragment stage has the type the
   * vertex stage writes it with ({@code written}), after interpolation, which drops unit length
   * (the registry's dropped axes) unless the weave trusts interpolated unit vectors ({@code
   * renormalize} false, weave --skip-renormalization).
   */
  static java.util.function.Function<Global, SemanticType> readType(
      Stage stage,
      TypeRegistry types,
      boolean renormalize,
      java.util.function.Function<Global, SemanticType> written) {
    if (stage != Stage.FRAGMENT) return Global::type;
    return g -> {
      if (g.kind() != GlobalKind.VARYING) return g.type();
      SemanticType t = written.apply(g);
      return renormalize ? types.afterInterpolation(t) : t;
    };
  }

  /** Records the product of coercing this value with the coercion node {@code producer}. */
  Value derive(Atom coercion, ProgramNode producer, String port, SemanticType type) {
    Value product = new Value(producer, port, null, false, this, type);
    byCoercion.put(coercion, product);
    root.products.add(product);
    return product;
  }

  /** The existing product of coercing this value with {@code coercion}, or null. */
  Value productOf(Atom coercion) {
    return byCoercion.get(coercion);
  }

  /** The return of the producer this value is; null for a global or a coercion product's root. */
  String port() {
    return port;
  }

  /** The GLSL identifier that holds this value. */
  String name() {
    if (literal != null) return literal;
    return global != null ? global.name() : producer.localName(port);
  }

  SemanticType type() {
    return type;
  }

  void setType(SemanticType type) {
    this.type = type;
  }

  /** The node that computes this value; null for a global. */
  ProgramNode producer() {
    return producer;
  }

  Global global() {
    return global;
  }

  /** True for a uniform the weaver introduced because no output or default fitted an input. */
  boolean isIntroduced() {
    return introduced;
  }

  /** The value this product was coerced from; null for a return or a global. */
  Value source() {
    return source;
  }

  /** The return or global this value derives from (itself when it is one). */
  Value root() {
    return root;
  }

  /** Every product derived from this root, in creation order. */
  List<Value> products() {
    return products;
  }

  Frequency frequency() {
    if (global == null) return Frequency.PIXEL;
    return switch (global.kind()) {
      case UNIFORM -> Frequency.MODEL;
      case VARYING, ATTRIBUTE -> Frequency.VERTEX;
    };
  }

  @Override
  public String toString() {
    return name() + ":" + type;
  }
}
