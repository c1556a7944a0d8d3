package org.shadeweaver.atoms;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.shadeweaver.Fixtures;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;

class AtomLibraryTest {
  @Test
  void theStandardLibraryLoadsCleanly() {
    AtomLibrary.Loaded loaded = AtomLibrary.standard();
    assertEquals(List.of(), loaded.diagnostics());
    AtomLibrary lib = loaded.library();
    for (String name :
        List.of(
            "ParallaxHeight",
            "NormalMap",
            "Reflect",
            "Refract",
            "CubeMap",
            "Fresnel",
            "Modulate",
            "1-x",
            "+")) {
      assertTrue(lib.atom(name) != null, name);
    }
    assertTrue(lib.coercions().size() >= 20);
  }

  @Test
  void coercionsAreOrderedByCostThenName() {
    List<Atom> c = Fixtures.standard().coercions();
    for (int i = 1; i < c.size(); i++) {
      Atom a = c.get(i - 1);
      Atom b = c.get(i);
      assertTrue(a.cost() < b.cost() || a.cost() == b.cost() && a.name().compareTo(b.name()) < 0);
    }
  }

  @Test
  void thePapersGlobalNamesAreKept() {
    AtomLibrary lib = Fixtures.standard();
    for (String g :
        List.of(
            "etaRatio",
            "fresBias",
            "fresScale",
            "fresPower",
            "evtCubeMap",
            "vIncoming_w",
            "nor",
            "bin",
            "tan",
            "matNorO2W",
            "normalMap",
            "heightTex",
            "bumpScale",
            "bumpBias",
            "vVew_t",
            "texCoo")) {
      assertTrue(lib.global(g) != null, g);
    }
  }

  @Test
  void aConflictingGlobalNamesBothPlaces() {
    AtomLibrary.Loaded loaded =
        Fixtures.withAtoms(
            true,
            """
        !!! START Odd
        !!! @uniform etaRatio:VEC3
        !!! @return r:FLOAT
        r = etaRatio.x;
        !!! END Odd
        """);
    Diagnostic d = only(loaded, DiagnosticCode.ATOM_GLOBAL_CONFLICT);
    assertEquals("test1.atom", d.position().path());
    assertEquals(2, d.position().line());
    assertTrue(d.message().contains("classpath:weaver/std/shading/Refract.atom"), d.message());
    assertTrue(d.message().contains("VEC3") && d.message().contains("FLOAT"), d.message());
  }

  @Test
  void globalKindsMustAgreeToo() {
    AtomLibrary.Loaded loaded =
        Fixtures.withAtoms(
            false,
            """
        !!! START A
        !!! @uniform g:FLOAT
        !!! @return r:FLOAT
        !!! END A
        """,
            """
        !!! START B
        !!! @varying g:FLOAT
        !!! @return r:FLOAT
        !!! END B
        """);
    Diagnostic d = only(loaded, DiagnosticCode.ATOM_GLOBAL_CONFLICT);
    assertEquals("test2.atom", d.position().path());
    assertTrue(d.message().contains("test1.atom:2"), d.message());
  }

  @Test
  void duplicateAtomsAndRoutinesNameTheFirstDefinition() {
    AtomLibrary.Loaded loaded =
        Fixtures.withAtoms(
            true,
            """
        !!! START Modulate
        !!! @return r:FLOAT
        !!! END Modulate
        !!! STARTROUTINE refractOrReflect
        vec3 refractOrReflect() { return vec3(0.0); }
        !!! ENDROUTINE refractOrReflect
        """);
    List<Diagnostic> errors = loaded.diagnostics().stream().filter(Diagnostic::isError).toList();
    assertEquals(2, errors.size(), errors.toString());
    assertTrue(errors.stream().allMatch(e -> e.code() == DiagnosticCode.ATOM_DUPLICATE));
    assertTrue(errors.get(1).message().contains("Modulate.atom"), errors.get(1).message());
  }

  @Test
  void unknownRoutinesStructsAndDefaultsAreErrors() {
    AtomLibrary.Loaded loaded =
        Fixtures.withAtoms(
            false,
            """
        !!! START A
        !!! @routine missing
        !!! @struct Nope
        !!! @param x:FLOAT = nowhere
        !!! @return r:FLOAT
        !!! END A
        """);
    assertEquals(
        List.of(
            DiagnosticCode.ATOM_UNKNOWN_ROUTINE,
            DiagnosticCode.ATOM_UNKNOWN_STRUCT,
            DiagnosticCode.ATOM_UNKNOWN_DEFAULT),
        loaded.diagnostics().stream().map(Diagnostic::code).toList());
  }

  @Test
  void foldersAreReadRecursivelyWithTheirRegistry(@TempDir Path dir) throws IOException {
    Files.createDirectories(dir.resolve("sub"));
    Files.writeString(dir.resolve("types.registry"), "axis alpha PRE : vector\n");
    Files.writeString(
        dir.resolve("sub/Premultiply.atom"),
        """
        !!! START Premultiply
        !!! @coercion cost=1
        !!! @param c:VEC4_RGB
        !!! @return p:VEC4_RGB_PRE
        p = vec4(c.rgb * c.a, c.a);
        !!! END Premultiply
        """);
    Files.writeString(dir.resolve("notes.txt"), "not an atom file");
    AtomLibrary.Loaded loaded = AtomLibrary.load(List.of(dir));
    assertFalse(loaded.hasErrors(), loaded.diagnostics().toString());
    assertTrue(loaded.library().atom("Premultiply").isCoercion());
  }

  @Test
  void garbageFilesAreRefusedAsText(@TempDir Path dir) throws IOException {
    Files.write(dir.resolve("garbage.atom"), new byte[] {(byte) 0x89, 'P', 'N', 'G', 0, 1, 2});
    Files.write(dir.resolve("latin1.atom"), new byte[] {'!', '!', '!', ' ', (byte) 0xE9});
    AtomLibrary.Loaded loaded = AtomLibrary.load(List.of(dir));
    assertEquals(
        List.of(DiagnosticCode.FILE_NOT_TEXT, DiagnosticCode.FILE_NOT_TEXT),
        loaded.diagnostics().stream().map(Diagnostic::code).toList());
  }

  @Test
  void aMissingFolderIsAnError() {
    AtomLibrary.Loaded loaded = AtomLibrary.load(List.of(Path.of("no/such/folder")));
    assertEquals(DiagnosticCode.FILE_UNREADABLE, loaded.diagnostics().get(0).code());
  }

  @Test
  void theGeneratedIndexListsEveryStandardAtomFileInOrder() throws IOException {
    Path root = Path.of("../atoms/src/main/resources/weaver/std");
    List<String> onDisk;
    try (Stream<Path> walk = Files.walk(root)) {
      onDisk =
          walk.filter(p -> p.toString().endsWith(".atom"))
              .map(p -> root.relativize(p).toString().replace('\\', '/'))
              .sorted()
              .toList();
    }
    String index;
    try (InputStream in = getClass().getClassLoader().getResourceAsStream("weaver/std/index.txt")) {
      index = new String(in.readAllBytes(), StandardCharsets.UTF_8);
    }
    List<String> listed =
        index.lines().map(String::trim).filter(l -> !l.isEmpty() && !l.startsWith("#")).toList();
    // The atoms module's build writes the index (atoms/pom.xml); load order is its sorted order.
    assertEquals(onDisk, listed, "the generated weaver/std/index.txt");
  }

  private static Diagnostic only(AtomLibrary.Loaded loaded, DiagnosticCode code) {
    List<Diagnostic> errors = loaded.diagnostics().stream().filter(Diagnostic::isError).toList();
    assertEquals(1, errors.size(), errors.toString());
    assertEquals(code, errors.get(0).code());
    return errors.get(0);
  }
}
