package org.shadeweaver.source;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

/** Diagnostics stay few and short, whatever the input. */
class DiagnosticsTest {
  @Test
  void atMostTheLimitAreKeptThenOneCountsTheRest() {
    Diagnostics d = new Diagnostics();
    for (int i = 1; i <= 1000; i++) {
      d.error(DiagnosticCode.TREE_SYNTAX, new Position("t.tree", i, 1), "bad " + i);
    }
    d.warning(DiagnosticCode.TREE_UNREACHABLE, new Position("t.tree", 1001, 1), "unused");
    List<Diagnostic> list = d.list();
    assertEquals(Limits.MAX_DIAGNOSTICS + 1, list.size());
    Diagnostic more = list.get(list.size() - 1);
    assertEquals(DiagnosticCode.LIMIT_DIAGNOSTICS, more.code());
    assertTrue(more.isError());
    assertEquals(Limits.MAX_DIAGNOSTICS + 1, more.position().line(), "at the first left out");
    assertTrue(
        more.message().startsWith("901 more diagnostics not shown (900 errors, 1 warnings)"),
        more.message());
    assertEquals(1000, d.errorCount());
    assertTrue(d.hasErrors());
  }

  @Test
  void hiddenErrorsStillCount() {
    Diagnostics d = new Diagnostics(1);
    d.warning(DiagnosticCode.TREE_UNREACHABLE, new Position("t.tree", 1, 1), "unused");
    d.error(DiagnosticCode.TREE_SYNTAX, new Position("t.tree", 2, 1), "bad");
    assertTrue(d.hasErrors());
    assertEquals(1, d.errorCount());
  }

  @Test
  void aLongLineIsQuotedAroundItsColumnOnly() {
    String line = "x".repeat(5000) + "^here" + "y".repeat(5000);
    Diagnostics d = new Diagnostics();
    d.register(new SourceFile("t.tree", line + "\n"));
    d.error(DiagnosticCode.TREE_SYNTAX, new Position("t.tree", 1, 5001), "bad");
    String[] shown = d.list().get(0).format().split("\n");
    assertEquals(3, shown.length);
    assertTrue(shown[1].length() < Limits.MAX_QUOTED_LINE + 20, shown[1]);
    assertTrue(shown[1].startsWith("    ...x") && shown[1].endsWith("y..."), shown[1]);
    assertEquals('^', shown[1].charAt(shown[2].length() - 1), "the caret is under its character");
  }

  @Test
  void controlCharactersAreShownAsQuestionMarks() {
    Diagnostics d = new Diagnostics();
    d.register(new SourceFile("t\n#x.tree", "node \u001b[31m = A\n"));
    d.error(DiagnosticCode.TREE_SYNTAX, new Position("t\n#x.tree", 1, 6), "bad '\u001b[31m'");
    String text = d.list().get(0).format();
    assertFalse(text.contains("\u001b"), text);
    assertEquals("t?#x.tree:1:6: error[T001]: bad '?[31m'\n    node ?[31m = A\n         ^", text);
  }

  @Test
  void everyCodeHasACategory() {
    for (DiagnosticCode c : DiagnosticCode.values()) assertTrue(c.category() != null, c.name());
    assertEquals(DiagnosticCode.Category.INTERNAL, DiagnosticCode.VALIDATION_REJECTED.category());
    assertEquals(
        DiagnosticCode.Category.TOOL_MISSING, DiagnosticCode.VALIDATION_TOOL_MISSING.category());
    assertEquals(
        DiagnosticCode.Category.BAD_USAGE, DiagnosticCode.USAGE_UNKNOWN_VARIANT.category());
    assertEquals(DiagnosticCode.Category.BAD_INPUT, DiagnosticCode.TREE_CYCLE.category());
  }
}
