package org.shadeweaver.weave;

import java.util.HashSet;
import java.util.Set;

/**
 * Hands out GLSL identifiers that are unique and never reserved (keywords, built-in functions such
 * as {@code mix}, {@code gl_} names, names with {@code __}). A clash gets the deterministic suffix
 * of its tag, the node id: {@code surfaceNormal} becomes {@code surfaceNormal_3}. After javapoet's
 * NameAllocator.
 */
public final class NameAllocator {
  private final Set<String> reserved;
  private final Set<String> taken;

  /**
   * An allocator with nothing taken yet that never gives out a {@code reserved} name.
   *
   * @param reserved the names no identifier may take: keywords, built-ins, the profile's own
   */
  public NameAllocator(Set<String> reserved) {
    this(reserved, 16);
  }

  /**
   * An allocator that expects to hand out about {@code expected} names: a large tree's name set is
   * sized once rather than rehashed as it grows.
   *
   * @param reserved the names no identifier may take: keywords, built-ins, the profile's own
   * @param expected about how many names will be taken
   */
  public NameAllocator(Set<String> reserved, int expected) {
    this.reserved = reserved;
    this.taken = new HashSet<>(Math.max(16, (int) (expected / 0.75f) + 1));
  }

  /**
   * {@return whether no generated identifier may take {@code name}: a reserved word, a {@code gl_}
   * name or one with {@code __}}
   *
   * @param name an identifier
   */
  public boolean isReserved(String name) {
    return reserved.contains(name) || name.startsWith("gl_") || name.contains("__");
  }

  /**
   * {@return whether {@code name} is neither taken nor reserved}
   *
   * @param name an identifier
   */
  public boolean isFree(String name) {
    return !taken.contains(name) && !isReserved(name);
  }

  /**
   * Marks a name as used (a global, a kept param); returns false if it already was.
   *
   * @param name the name to claim
   * @return true when it was free
   */
  public boolean claim(String name) {
    return taken.add(name);
  }

  /**
   * A new name from {@code suggestion}: itself if free and {@code keepIfFree}, else the suggestion
   * with the tag appended, then a counter. A suffixed name is never one of {@code avoid} (the
   * identifiers of the body the name will live in, where it would clash with a local). The stem is
   * first made unreserved ({@link #stem}), so the counter always reaches a free name.
   *
   * @param suggestion the name wanted, such as a port's
   * @param tag the suffix a clash gets, such as a node id
   * @param keepIfFree whether the suggestion itself may be given out
   * @param avoid names a suffixed name must not take
   * @return the new name, claimed
   */
  public String newName(String suggestion, String tag, boolean keepIfFree, Set<String> avoid) {
    if (keepIfFree && isFree(suggestion)) {
      taken.add(suggestion);
      return suggestion;
    }
    String stem = stem(suggestion);
    String base = (stem.endsWith("_") ? stem : stem + "_") + tag;
    String candidate = base;
    for (int k = 2; !isFree(candidate) || avoid.contains(candidate); k++) {
      if (k > 1_000_000) throw new IllegalStateException("no free name for '" + suggestion + "'");
      candidate = base + "_" + k;
    }
    taken.add(candidate);
    return candidate;
  }

  /**
   * {@code suggestion} without what reserves it whatever is appended: runs of {@code _} become one
   * (no {@code __}), and a stem that would start a {@code gl_} name gets a {@code v} in front
   * ({@code gl_in} gives {@code vgl_in_3}).
   */
  static String stem(String suggestion) {
    // Most suggestions have no "__": skip the regex, which compiles a pattern every call.
    String s = suggestion.contains("__") ? suggestion.replaceAll("_{2,}", "_") : suggestion;
    if (s.startsWith("gl_") || s.equals("gl")) s = "v" + s;
    return s.isEmpty() ? "v" : s;
  }
}
