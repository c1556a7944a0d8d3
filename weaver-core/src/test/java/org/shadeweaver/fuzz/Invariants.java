package org.shadeweaver.fuzz;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.atoms.Routine;
import org.shadeweaver.program.WovenNode;
import org.shadeweaver.source.CommentText;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.tree.Feature;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeNode;

/**
 * What must hold whatever the input: the fuzz tests and properties assert these. Nothing throws
 * (checked by simply running); errors are positioned, short and never the weaver's own fault; a
 * failed weave says why; user text reaches the shader only inside comments it cannot end.
 */
final class Invariants {
  private Invariants() {}

  /** Every diagnostic is one headline (plus its quote), in a known file, none internal. */
  static void diagnostics(List<Diagnostic> diagnostics, Set<String> paths) {
    for (Diagnostic d : diagnostics) {
      String text = d.format();
      assertFalse(d.headline().contains("\n"), text);
      assertTrue(text.length() < 2_000, () -> "a long diagnostic: " + text.length());
      assertFalse(
          d.code().category() == DiagnosticCode.Category.INTERNAL && d.isError(),
          () -> "the weaver blamed itself: " + text);
      if (!d.isError()) continue;
      String path = d.position().path();
      assertTrue(
          paths.contains(path) || path.startsWith("classpath:") || path.startsWith("../examples/"),
          () -> "an error outside the inputs: " + text);
      assertTrue(
          d.position().line() >= 1 || d.code() == DiagnosticCode.TREE_EMPTY,
          () -> "an error without a line: " + text);
    }
  }

  /** A failed weave has a positioned error; a successful one has GLSL and no error. */
  static void outcome(WeaveResult r) {
    if (r.succeeded()) {
      assertNotNull(r.glsl());
      assertTrue(r.errors().isEmpty());
    } else {
      assertTrue(
          r.errors().stream().anyMatch(e -> e.position().line() >= 1),
          () -> "a failed weave without a positioned error: " + r.diagnostics());
    }
  }

  /** Names of a tree that parsed cleanly can be written into comments. */
  static void safeTree(ShadeTree tree) {
    assertTrue(printable(tree.name()) && printable(tree.path()), tree.name());
    for (TreeNode n : tree.nodes()) assertTrue(printable(n.id()) && printable(n.atom()), n.id());
    for (Feature f : tree.features()) assertTrue(printable(f.name()), f.name());
  }

  /** Docs and names of a library that loaded cleanly can be written into comments. */
  static void safeAtoms(List<Atom> atoms) {
    for (Atom a : atoms) {
      assertTrue(printable(a.name()), a.name());
      for (String doc : a.docs()) assertTrue(CommentText.isSafe(doc), doc);
      for (Port p : a.params()) assertTrue(CommentText.isSafe(p.doc()), p.doc());
      for (Port p : a.returns()) assertTrue(CommentText.isSafe(p.doc()), p.doc());
      a.globals().forEach(g -> assertTrue(CommentText.isSafe(g.doc()), g.doc()));
    }
  }

  /**
   * The woven text holds no carriage return, and every line that is not a line of an atom body or
   * routine is the weaver's own: no directive but {@code #version} and {@code #define}, no comment
   * ending in a backslash. So no tree text, name or doc became code.
   */
  static void noTextBecameCode(WeaveResult r) {
    if (!r.succeeded()) return;
    check(r.glsl(), r.program().nodes(), r.program().routines());
    if (r.vertex() != null)
      check(r.vertex().glsl(), r.vertex().program().nodes(), r.vertex().program().routines());
  }

  private static void check(String glsl, List<WovenNode> nodes, List<Routine> routines) {
    assertFalse(glsl.contains("\r"), "a carriage return in the woven shader");
    Set<String> bodyLines = new HashSet<>();
    for (WovenNode n : nodes)
      if (n.body() != null) bodyLines.addAll(List.of(n.body().split("\n", -1)));
    for (Routine rt : routines) bodyLines.addAll(List.of(rt.body().split("\n", -1)));
    for (String line : glsl.split("\n", -1)) {
      if (bodyLines.contains(line)) continue;
      String t = line.strip();
      if (t.startsWith("#")) {
        assertTrue(
            t.startsWith("#version ") || t.matches("#define [A-Za-z_][A-Za-z0-9_]* [A-Za-z0-9_]+"),
            () -> "a directive the weaver did not write: " + line);
      }
      for (int i = 0; i < line.length(); i++) {
        assertFalse(
            CommentText.breaksComment(line.charAt(i)) && line.charAt(i) != '\t',
            () -> "a control character in: " + line);
      }
      if (line.contains("//"))
        assertFalse(line.stripTrailing().endsWith("\\"), () -> "continues: " + line);
    }
  }

  /** Two weaves of the same request gave the same text. */
  static void sameText(WeaveResult a, WeaveResult b) {
    assertEquals(a.glsl(), b.glsl());
    assertEquals(
        a.vertex() == null ? null : a.vertex().glsl(),
        b.vertex() == null ? null : b.vertex().glsl());
    assertEquals(
        a.diagnostics().stream().map(Diagnostic::format).toList(),
        b.diagnostics().stream().map(Diagnostic::format).toList());
  }

  private static boolean printable(String s) {
    if (s == null) return true;
    for (int i = 0; i < s.length(); i++) if (CommentText.breaksComment(s.charAt(i))) return false;
    return true;
  }
}
