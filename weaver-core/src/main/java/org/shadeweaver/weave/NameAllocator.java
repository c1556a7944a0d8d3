package org.shadeweaver.weave;

import java.util.HashSet;
import java.util.Set;

/**
 * Hands out GLSL identifiers that are unique and never reserved (keywords, built-in functions
 * such as {@code mix}, {@code gl_} names, names with {@code __}). A clash gets the deterministic
 * suffix of its tag, the node id: {@code surfaceNormal} becomes {@code surfaceNormal_3}.
 * After javapoet's NameAllocator.
 */
public final class NameAllocator {
  private final Set<String> reserved;
  private final Set<String> taken = new HashSet<>();

  public NameAllocator(Set<String> reserved) {
    this.reserved = reserved;
  }

  public boolean isReserved(String name) {
    return reserved.contains(name) || name.startsWith("gl_") || name.contains("__");
  }

  public boolean isFree(String name) {
    return !taken.contains(name) && !isReserved(name);
  }

  /** Marks a name as used (a global, a kept param); returns false if it already was. */
  public boolean claim(String name) {
    return taken.add(name);
  }

  /**
   * A new name from {@code suggestion}: itself if free and {@code keepIfFree}, else the suggestion
   * with the tag appended, then a counter. A suffixed name is never one of {@code avoid} (the
   * identifiers of the body the name will live in, where it would clash with a local).
   */
  public String newName(String suggestion, String tag, boolean keepIfFree, Set<String> avoid) {
    if (keepIfFree && isFree(suggestion)) {
      taken.add(suggestion);
      return suggestion;
    }
    String base = (suggestion.endsWith("_") ? suggestion : suggestion + "_") + tag;
    String candidate = base;
    for (int k = 2; !isFree(candidate) || avoid.contains(candidate); k++) candidate = base + "_" + k;
    taken.add(candidate);
    return candidate;
  }
}
