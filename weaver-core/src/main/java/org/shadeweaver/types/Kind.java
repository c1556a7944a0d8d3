package org.shadeweaver.types;

import java.util.List;
import java.util.Map;

/**
 * The first part of a semantic type name: {@code VEC3}, {@code FLOAT}, {@code MAT4}, {@code TEX2D}.
 * Kinds of one family share their axes; the family's {@code any} kind ({@code VEC_}) covers every
 * kind of the family. Interned by the registry, so identity equality is enough.
 */
public final class Kind {
  private final String name;
  private final String family;
  private final boolean any;
  private final boolean opaque;
  private final String storage;
  private final Map<String, String> storageByCode;

  Kind(
      String name,
      String family,
      boolean any,
      boolean opaque,
      String storage,
      Map<String, String> storageByCode) {
    this.name = name;
    this.family = family;
    this.any = any;
    this.opaque = opaque;
    this.storage = storage;
    this.storageByCode = Map.copyOf(storageByCode);
  }

  /** {@return the kind's name as the registry declares it, such as {@code VEC3}} */
  public String name() {
    return name;
  }

  /** {@return the family whose axes the kind shares, such as {@code VEC} for every vector kind} */
  public String family() {
    return family;
  }

  /**
   * True for a wildcard kind such as {@code VEC_}, which covers every kind of its family.
   *
   * @return whether this kind is its family's wildcard
   */
  public boolean isAny() {
    return any;
  }

  /**
   * True for samplers: GLSL cannot hold them in local variables, so links substitute names.
   *
   * @return whether values of this kind are opaque
   */
  public boolean isOpaque() {
    return opaque;
  }

  /**
   * The GLSL storage type for a type of this kind with the given codes, or null when it has none (a
   * wildcard kind). A code with its own storage ({@code I} gives {@code ivec3}) wins.
   *
   * @param codes a type's slots, in axis order, wildcards as null
   * @return the GLSL type name, or null
   */
  public String storage(List<String> codes) {
    // Indexed: this runs for every local of a woven stage, and an iterator is an allocation.
    for (int i = 0; i < codes.size(); i++) {
      String code = codes.get(i);
      if (code != null && storageByCode.containsKey(code)) return storageByCode.get(code);
    }
    return storage;
  }

  /**
   * The spelling in type names: {@code VEC_} for the wildcard vector kind.
   *
   * @return the name as written in type names
   */
  public String spelling() {
    return name;
  }

  @Override
  public String toString() {
    return name;
  }
}
