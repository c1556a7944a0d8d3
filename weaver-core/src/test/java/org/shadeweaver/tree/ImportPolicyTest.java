package org.shadeweaver.tree;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;

/** Where imports come from: by default as before, searched in include folders, or confined. */
class ImportPolicyTest {
  @TempDir Path dir;
  private final Diagnostics diagnostics = new Diagnostics();

  private Path write(String name, String text) throws IOException {
    Path file = dir.resolve(name);
    Files.createDirectories(file.getParent());
    Files.writeString(file, text);
    return file;
  }

  private ShadeTree parse(Path file, ImportPolicy policy) {
    return new TreeParser(diagnostics, policy).parse(SourceFile.read(file, diagnostics));
  }

  private List<DiagnosticCode> errorCodes() {
    return diagnostics.list().stream().filter(Diagnostic::isError).map(Diagnostic::code).toList();
  }

  @Test
  void byDefaultAnImportIsRelativeToItsFileAndMayLeadAnywhere() throws IOException {
    write("lib/effect.tree", "node e = CubeMap\n");
    Path main = write("trees/main.tree", "import \"../lib/effect.tree\" as fx\n");
    ShadeTree t = parse(main, ImportPolicy.relative());
    assertEquals(List.of(), errorCodes());
    assertEquals("fx.e", t.nodes().get(0).id());
  }

  @Test
  void includeFoldersAreSearchedAfterTheImportingFilesFolder() throws IOException {
    write("lib/effect.tree", "node e = CubeMap\n");
    write("trees/effect.tree", "node local = CubeMap\n");
    Path main =
        write("trees/main.tree", "import \"effect.tree\" as a\nimport \"other.tree\" as b\n");
    write("lib/other.tree", "node o = CubeMap\n");
    ShadeTree t = parse(main, ImportPolicy.searching(List.of(dir.resolve("lib"))));
    assertEquals(List.of(), errorCodes());
    assertEquals(List.of("a.local", "b.o"), t.nodes().stream().map(TreeNode::id).toList());
  }

  @Test
  void aMissingImportSaysWhereItLooked() throws IOException {
    Path main = write("trees/main.tree", "import \"gone.tree\" as a\n");
    parse(main, ImportPolicy.searching(List.of(dir.resolve("lib"))));
    Diagnostic e = diagnostics.list().get(0);
    assertEquals(DiagnosticCode.TREE_IMPORT_MISSING, e.code());
    assertTrue(e.message().contains("lib/gone.tree"), e.message());
  }

  @Test
  void aConfinedTreeImportsNothingOutsideItsRootsAndQuotesNothingFromThere() throws IOException {
    Path secret = write("secret/passwords.tree", "root:hunter2\n");
    Path main =
        write(
            "trees/main.tree",
            "node e = CubeMap\nimport \"../secret/passwords.tree\" as s\n"
                + "import \""
                + secret
                + "\" as t\n");
    parse(main, ImportPolicy.confined(List.of(dir.resolve("trees")), List.of()));
    assertEquals(
        List.of(DiagnosticCode.TREE_IMPORT_DENIED, DiagnosticCode.TREE_IMPORT_DENIED),
        errorCodes());
    for (Diagnostic d : diagnostics.list()) {
      assertEquals(main.toString(), d.position().path());
      assertFalse(d.format().contains("hunter2"), d.format());
    }
  }

  @Test
  void aLinkCannotLeadOutOfTheRoots() throws IOException {
    write("secret/effect.tree", "node e = CubeMap\n");
    Path main = write("trees/main.tree", "import \"link.tree\" as s\n");
    Files.createSymbolicLink(dir.resolve("trees/link.tree"), dir.resolve("secret/effect.tree"));
    parse(main, ImportPolicy.confined(List.of(dir.resolve("trees")), List.of()));
    assertEquals(List.of(DiagnosticCode.TREE_IMPORT_DENIED), errorCodes());
  }

  @Test
  void insideTheRootsImportsWork() throws IOException {
    write("trees/fx/effect.tree", "node e = CubeMap\n");
    Path main = write("trees/main.tree", "import \"fx/effect.tree\" as a\n");
    ShadeTree t = parse(main, ImportPolicy.confined(List.of(dir.resolve("trees")), List.of()));
    assertEquals(List.of(), errorCodes());
    assertEquals(1, t.nodes().size());
  }

  @Test
  void onlyTreeFilesAreImportedWhateverThePolicy() throws IOException {
    write("notes.txt", "node e = CubeMap\n");
    Path main = write("main.tree", "import \"notes.txt\" as n\n");
    parse(main, ImportPolicy.relative());
    assertEquals(List.of(DiagnosticCode.TREE_IMPORT_DENIED), errorCodes());
  }
}
