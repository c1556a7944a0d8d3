package org.shadeweaver.fuzz;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Named;
import org.junit.jupiter.params.provider.Arguments;

/**
 * Seed inputs of the fuzz tests, read from the files the other tests use, so they never go stale:
 * the examples, the bad-input folders, the standard library. Paths are relative to the weaver-core
 * module, where Maven runs its tests.
 */
final class Seeds {
  static final Path EXAMPLES = Path.of("../examples");
  static final Path BAD_INPUT = Path.of("src/test/resources/bad-input");
  static final Path BAD_ATOMS = Path.of("src/test/resources/bad-atoms");
  static final Path STANDARD = Path.of("../atoms/src/main/resources/weaver/std");
  static final Path CLI_TESTS = Path.of("../weaver-cli/src/test/resources");

  private Seeds() {}

  /** Every file under {@code roots} whose name ends with one of {@code endings}, sorted. */
  static List<Path> files(List<Path> roots, String... endings) {
    List<Path> out = new ArrayList<>();
    for (Path root : roots) {
      if (!Files.isDirectory(root)) continue;
      try (Stream<Path> walk = Files.walk(root)) {
        walk.filter(Files::isRegularFile)
            .filter(
                p -> {
                  String n = p.getFileName().toString();
                  for (String e : endings) if (n.endsWith(e)) return true;
                  return false;
                })
            .sorted()
            .forEach(out::add);
      } catch (IOException e) {
        throw new UncheckedIOException(e);
      }
    }
    return out;
  }

  static byte[] bytes(Path file) {
    try {
      return Files.readAllBytes(file);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  static List<Path> trees() {
    return files(List.of(EXAMPLES, BAD_INPUT, CLI_TESTS), ".tree");
  }

  static List<Path> atomFiles() {
    return files(List.of(STANDARD, BAD_INPUT, BAD_ATOMS, CLI_TESTS), ".atom", ".glsl");
  }

  /** One JUnit argument per seed, named after its file so a failing seed is easy to find. */
  static Stream<Arguments> named(List<Path> files) {
    return files.stream().map(f -> Arguments.of(Named.of(f.toString(), bytes(f))));
  }

  /**
   * A whole-weave input: an options byte, then the tree, or (atoms not null) the atom file, a NUL
   * and the tree (see {@link WeaveFuzzTest}). NUL cannot occur in text the weaver reads, so it
   * splits unambiguously.
   */
  static byte[] weaveInput(int options, byte[] atoms, byte[] tree) {
    int head = atoms == null ? 1 : 2 + atoms.length;
    byte[] out = new byte[head + tree.length];
    out[0] = (byte) options;
    if (atoms != null) System.arraycopy(atoms, 0, out, 1, atoms.length);
    System.arraycopy(tree, 0, out, head, tree.length);
    return out;
  }

  static byte[] utf8(String text) {
    return text.getBytes(StandardCharsets.UTF_8);
  }
}
