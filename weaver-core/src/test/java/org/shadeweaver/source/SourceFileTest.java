package org.shadeweaver.source;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Lines end where editors and glslang end them; files are bounded before they are read. */
class SourceFileTest {
  @TempDir Path dir;

  @Test
  void aCarriageReturnAloneEndsALine() {
    SourceFile f = new SourceFile("t", "a\rb\r\nc\nd");
    assertEquals(List.of("a", "b", "c", "d"), f.lines());
  }

  @Test
  void aFileOverTheLimitIsRefusedBeforeItIsRead() throws IOException {
    Path big = dir.resolve("big.tree");
    Files.write(big, new byte[Limits.MAX_FILE_BYTES + 1]);
    Diagnostics d = new Diagnostics();
    assertNull(SourceFile.read(big, d));
    assertEquals(DiagnosticCode.LIMIT_FILE_SIZE, d.list().get(0).code());
    assertEquals(1, d.list().size());
  }

  @Test
  void anEndlessFileCostsNoMoreThanTheLimit() {
    Path zero = Path.of("/dev/zero");
    if (!Files.exists(zero)) return;
    Diagnostics d = new Diagnostics();
    assertNull(SourceFile.read(zero, d));
    assertEquals(DiagnosticCode.LIMIT_FILE_SIZE, d.list().get(0).code());
  }

  @Test
  void aLongLineIsRefusedWithItsPosition() {
    SourceFile f =
        new SourceFile(
            "t.tree",
            "node a = A\n"
                + "x".repeat(Limits.MAX_LINE_LENGTH + 1)
                + "\n"
                + "y".repeat(Limits.MAX_LINE_LENGTH + 5)
                + "\n");
    Diagnostics d = new Diagnostics();
    assertFalse(f.withinLimits(d));
    Diagnostic e = d.list().get(0);
    assertEquals(DiagnosticCode.LIMIT_LINE_LENGTH, e.code());
    assertEquals(2, e.position().line());
    assertEquals(Limits.MAX_LINE_LENGTH + 1, e.position().column());
    assertTrue(e.message().contains("1 more lines are too long"), e.message());
    assertTrue(new SourceFile("t", "short\n").withinLimits(new Diagnostics()));
  }
}
