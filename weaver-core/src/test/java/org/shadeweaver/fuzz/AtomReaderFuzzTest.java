package org.shadeweaver.fuzz;

import static org.junit.jupiter.api.Assertions.assertTrue;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.util.List;
import java.util.Set;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;

/**
 * Fuzzes the atom reader: any bytes as an atom file, loaded on their own (the library's checks
 * across files run too). In {@code mvn verify} only the seeds run (Jazzer's regression mode);
 * {@code scripts/fuzz atoms} fuzzes. A finding becomes a file in the bad-input folder.
 */
class AtomReaderFuzzTest {
  private static final AtomicInteger RUNS = new AtomicInteger();

  static Stream<Arguments> seeds() {
    return Seeds.named(Seeds.atomFiles());
  }

  @MethodSource("seeds")
  @FuzzTest(maxDuration = "10m")
  void atomReader(byte[] input) {
    RUNS.incrementAndGet();
    Diagnostics read = new Diagnostics();
    SourceFile file = SourceFile.fromBytes("fuzz.atom", input, read);
    Invariants.diagnostics(read.list(), Set.of("fuzz.atom"));
    if (file == null) return;
    AtomLibrary.Loaded loaded = AtomLibrary.fromSources(List.of(), List.of(file), false);
    Invariants.diagnostics(loaded.diagnostics(), Set.of("fuzz.atom"));
    if (!loaded.hasErrors()) Invariants.safeAtoms(loaded.library().atoms());
  }

  /** The seeds really ran: one invocation each, and the empty input. */
  @AfterAll
  static void everySeedRan() {
    int seeds = Seeds.atomFiles().size();
    assertTrue(seeds > 50 && RUNS.get() > seeds, "ran " + RUNS.get() + " of " + seeds + " seeds");
  }
}
