package org.shadeweaver.fuzz;

import static org.junit.jupiter.api.Assertions.assertTrue;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.shadeweaver.Fixtures;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.tree.ImportPolicy;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeChecker;
import org.shadeweaver.tree.TreeParser;

/**
 * Fuzzes the tree reader and checker: any bytes as a tree file that sits in {@code examples/} and
 * may import the effect files there (confined to that folder). Seeds: every tree of the examples
 * and the bad-input folder. {@code scripts/fuzz trees} fuzzes.
 */
class TreeReaderFuzzTest {
  private static final AtomicInteger RUNS = new AtomicInteger();
  private static final String PATH = "../examples/fuzz.tree";
  private static final ImportPolicy POLICY =
      ImportPolicy.confined(List.of(Path.of("../examples")), List.of());

  static Stream<Arguments> seeds() {
    return Seeds.named(Seeds.trees());
  }

  @MethodSource("seeds")
  @FuzzTest(maxDuration = "10m")
  void treeReader(byte[] input) {
    RUNS.incrementAndGet();
    Diagnostics diagnostics = new Diagnostics();
    SourceFile file = SourceFile.fromBytes(PATH, input, diagnostics);
    if (file != null) {
      ShadeTree tree = new TreeParser(diagnostics, POLICY).parse(file);
      TreeChecker.checkStructure(tree, diagnostics);
      TreeChecker.checkAtoms(tree, Fixtures.standard(), diagnostics);
      if (!diagnostics.hasErrors()) Invariants.safeTree(tree);
    }
    Invariants.diagnostics(diagnostics.list(), Set.of(PATH));
  }

  @AfterAll
  static void everySeedRan() {
    int seeds = Seeds.trees().size();
    assertTrue(seeds > 30 && RUNS.get() > seeds, "ran " + RUNS.get() + " of " + seeds + " seeds");
  }
}
