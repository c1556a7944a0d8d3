package org.shadeweaver.atoms;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.shadeweaver.Fixtures;

/** docs/atoms.md is the catalogue of the standard library; it must not go stale. */
class AtomCatalogueTest {
  private static final Path DOC = Path.of("../docs/atoms.md");

  @Test
  void theCheckedInCatalogueIsCurrent() throws IOException {
    String current = AtomCatalogue.markdown(Fixtures.standard());
    String checkedIn = Files.exists(DOC) ? Files.readString(DOC, StandardCharsets.UTF_8) : "";
    if (current.equals(checkedIn)) return;
    if (Boolean.getBoolean("weaver.update")) {
      Files.writeString(DOC, current, StandardCharsets.UTF_8);
      fail("rewrote docs/atoms.md (-Dweaver.update=true); review and commit it");
    }
    fail(
        "docs/atoms.md is stale: run `weaver-cli/weaver atoms --markdown > docs/atoms.md`"
            + " (or mvn test -Dweaver.update=true) and commit it");
  }

  @Test
  void everyAtomIsListedWithItsPorts() {
    String md = AtomCatalogue.markdown(Fixtures.standard());
    for (Atom a : Fixtures.standard().atoms()) {
      assertTrue(md.contains("### `" + a.name() + "`"), a.name());
    }
    assertTrue(md.contains("| param | `cubeMap` | `TEXCUBE` | `evtCubeMap` |"), md);
  }
}
