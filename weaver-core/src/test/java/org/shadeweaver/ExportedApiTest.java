package org.shadeweaver;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.io.InputStream;
import java.lang.module.ModuleDescriptor;
import java.lang.reflect.Constructor;
import java.lang.reflect.Field;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * The exported API, listed: every public type of every package module-info exports, with its public
 * constructors, methods and fields. A change to the API changes the listing, so it shows in review;
 * {@code -Dweaver.update=true} rewrites it (and still fails).
 */
class ExportedApiTest {
  private static final Path LISTING = Path.of("src/test/resources/exported-api.txt");
  private static final Path CLASSES = Path.of("target/classes");

  @Test
  void theExportedApiIsTheCheckedInListing() throws Exception {
    String current = listing();
    String checkedIn =
        Files.exists(LISTING) ? Files.readString(LISTING, StandardCharsets.UTF_8) : "";
    if (current.equals(checkedIn)) return;
    if (Boolean.getBoolean("weaver.update")) {
      Files.writeString(LISTING, current, StandardCharsets.UTF_8);
      fail("rewrote " + LISTING + " (-Dweaver.update=true); review the API change and commit it");
    }
    fail(
        LISTING
            + " differs from the exported API: review the change, then rerun with"
            + " -Dweaver.update=true and commit the listing");
  }

  @Test
  void theWeavingPhasesAreNotExported() throws IOException {
    List<String> exported = exports();
    assertFalse(exported.contains("org.shadeweaver.weave"), exported::toString);
    assertTrue(exported.contains("org.shadeweaver"), exported::toString);
  }

  private static List<String> exports() throws IOException {
    try (InputStream in = Files.newInputStream(CLASSES.resolve("module-info.class"))) {
      ModuleDescriptor d = ModuleDescriptor.read(in);
      return d.exports().stream().map(ModuleDescriptor.Exports::source).sorted().toList();
    }
  }

  private static String listing() throws Exception {
    StringBuilder out = new StringBuilder("# The exported API of weaver-core (ExportedApiTest).\n");
    for (String pkg : exports()) {
      out.append("\npackage ").append(pkg).append('\n');
      for (Class<?> c : publicTypes(pkg)) {
        out.append("  ").append(describe(c)).append('\n');
        for (String member : members(c)) out.append("    ").append(member).append('\n');
      }
    }
    return out.toString();
  }

  private static List<Class<?>> publicTypes(String pkg) throws Exception {
    Path dir = CLASSES.resolve(pkg.replace('.', '/'));
    List<String> names = new ArrayList<>();
    try (Stream<Path> files = Files.list(dir)) {
      files
          .map(p -> p.getFileName().toString())
          .filter(n -> n.endsWith(".class"))
          .filter(n -> !n.equals("package-info.class"))
          .sorted()
          .forEach(names::add);
    }
    List<Class<?>> out = new ArrayList<>();
    for (String n : names) {
      Class<?> c =
          Class.forName(
              pkg + "." + n.substring(0, n.length() - 6),
              false,
              ExportedApiTest.class.getClassLoader());
      if (isVisible(c)) out.add(c);
    }
    return out;
  }

  /** Public, and public all the way out (a public nested type of a package-private one is not). */
  private static boolean isVisible(Class<?> c) {
    for (Class<?> k = c; k != null; k = k.getEnclosingClass()) {
      if (!Modifier.isPublic(k.getModifiers()) || k.isAnonymousClass() || k.isLocalClass()) {
        return false;
      }
    }
    return true;
  }

  private static String describe(Class<?> c) {
    String kind =
        c.isRecord() ? "record" : c.isEnum() ? "enum" : c.isInterface() ? "interface" : "class";
    return Modifier.toString(
            c.getModifiers() & ~Modifier.INTERFACE & ~Modifier.ABSTRACT
                | (c.isInterface() ? 0 : c.getModifiers() & Modifier.ABSTRACT))
        + " "
        + kind
        + " "
        + c.getName();
  }

  private static TreeSet<String> members(Class<?> c) {
    TreeSet<String> out = new TreeSet<>();
    for (Constructor<?> k : c.getDeclaredConstructors()) {
      if (Modifier.isPublic(k.getModifiers()) && !c.isEnum()) out.add(k.toGenericString());
    }
    for (Method m : c.getDeclaredMethods()) {
      if (Modifier.isPublic(m.getModifiers()) && !m.isSynthetic() && !m.isBridge()) {
        out.add(m.toGenericString());
      }
    }
    for (Field f : c.getDeclaredFields()) {
      if (Modifier.isPublic(f.getModifiers()) && !f.isSynthetic()) out.add(f.toGenericString());
    }
    return out;
  }
}
