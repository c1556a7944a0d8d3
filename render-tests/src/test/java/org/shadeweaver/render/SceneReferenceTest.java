package org.shadeweaver.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * The scene-file reference (SceneParser's Javadoc) and the README list the mesh and texture kinds
 * as the {@link MeshKind} and {@link TextureKind} tables the parser and the builders use: one fact,
 * written once, checked here.
 */
class SceneReferenceTest {
  static final Path PARSER =
      Path.of("render-tests/src/main/java/org/shadeweaver/render/SceneParser.java");
  static final Path README = Path.of("README.md");

  /** The statement lines of the Javadoc's {@code <pre>} block, without their comments. */
  static List<String> reference() throws IOException {
    String source = Files.readString(PARSER);
    String pre = source.substring(source.indexOf("<pre>") + 5, source.indexOf("</pre>"));
    List<String> out = new ArrayList<>();
    for (String line : pre.split("\n")) {
      String s = line.strip();
      if (s.startsWith("*")) s = s.substring(1);
      int comment = s.indexOf('#');
      s = (comment < 0 ? s : s.substring(0, comment)).strip();
      if (!s.isEmpty()) out.add(s);
    }
    return out;
  }

  static List<String> startingWith(List<String> lines, String prefix) {
    return lines.stream().filter(l -> l.startsWith(prefix)).toList();
  }

  @Test
  void meshKindsAreListedAsTheTableHasThem() throws IOException {
    List<String> table = new ArrayList<>();
    for (MeshKind k : MeshKind.values()) table.add(k.synopsis());
    assertEquals(table, startingWith(reference(), "mesh "), PARSER.toString());
    String readme = "`mesh " + String.join("|", MeshKind.keywords()) + " ...`";
    assertTrue(Files.readString(README).contains(readme), "README.md should read " + readme);
  }

  @Test
  void textureKindsAreListedAsTheTableHasThem() throws IOException {
    List<String> table = new ArrayList<>();
    List<String> usages = new ArrayList<>();
    for (TextureKind k : TextureKind.values()) {
      table.add(k.synopsis());
      usages.add(k.usage());
    }
    assertEquals(table, startingWith(reference(), "texture "), PARSER.toString());
    String readme = "`texture NAME = " + String.join("|", usages) + "`";
    assertTrue(Files.readString(README).contains(readme), "README.md should read " + readme);
  }
}
