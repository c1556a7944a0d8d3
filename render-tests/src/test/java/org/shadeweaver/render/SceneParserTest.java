package org.shadeweaver.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;

class SceneParserTest {
  private final Diagnostics diagnostics = new Diagnostics();

  private Scene parse(String text) {
    return new SceneParser(diagnostics).parse(new SourceFile("s.scene", text), Path.of("."));
  }

  @Test
  void everyStatement() {
    Scene s =
        parse(
            """
        # a comment
        mesh torus major=1.5 minor=0.25   # trailing comment
        model translate=0,1,0 rotate=0,30,0 scale=2
        camera eye=0,0.6,3.2 target=0,0,0 up=0,1,0 fov=40 near=0.1 far=50
        light position=2,3,2.5 color=1,0.9,0.8
        projector eye=2,4,2 fov=50 near=0.5 far=20
        uniform etaRatio = 0.66
        uniform diffuseColor=0.8,0.2,0.1
        texture heightTex = bumps size=64 count=10 seed=3
        texture normalMap = normals-from heightTex strength=4
        texture grid = checker size=32 squares=4 a=1,1,1 b=0,0,0
        texture evtCubeMap = sky size=16
        texture photo = png "some dir/photo.png" srgb=0
        shadow shadowMap size=512
        background 0.1,0.1,0.12
        image width=320 height=200
        """);
    assertEquals(List.of(), diagnostics.list());
    assertNotNull(s);
    assertEquals(MeshKind.TORUS, s.mesh().kind());
    assertEquals(1.5, s.mesh().get("major"));
    assertEquals(64, s.mesh().get("segments"));
    assertArrayEquals(new double[] {2, 2, 2}, s.model().scale());
    assertEquals(40, s.camera().fovDegrees());
    assertArrayEquals(new double[] {0, 1, 0}, s.projector().up());
    assertEquals(20, s.projector().far());
    assertArrayEquals(new double[] {1, 0.9, 0.8}, s.light().color());
    assertArrayEquals(new double[] {0.8, 0.2, 0.1}, s.uniforms().get("diffuseColor").values());
    assertEquals(7, s.uniforms().get("etaRatio").position().line());
    assertEquals(9, s.uniforms().get("etaRatio").position().column());
    assertEquals("heightTex", s.textures().get("normalMap").argument());
    assertEquals("some dir/photo.png", s.textures().get("photo").argument());
    assertEquals(0, s.textures().get("photo").number("srgb"));
    assertTrue(s.textures().get("evtCubeMap").isCube());
    assertEquals(TextureKind.SKY, s.textures().get("evtCubeMap").kind());
    assertEquals(512, s.shadow().size());
    assertArrayEquals(new double[] {0.1, 0.1, 0.12, 1}, s.background());
    assertEquals(320, s.width());
    assertEquals(200, s.height());
  }

  @Test
  void defaults() {
    Scene s = parse("mesh sphere\n");
    assertNotNull(s);
    assertEquals(32, s.mesh().get("rings"));
    assertEquals(Scene.DEFAULT_CAMERA, s.camera());
    assertNull(s.light());
    assertNull(s.projector());
    assertEquals(256, s.width());
    assertArrayEquals(new double[] {0, 0, 0, 1}, s.background());
    assertEquals(Mat4.identity(), s.model().matrix());
  }

  @Test
  void missingMeshIsAnErrorAtTheTop() {
    assertNull(parse("camera eye=0,0,3\n"));
    assertEquals(1, diagnostics.list().size());
    Diagnostic d = diagnostics.list().get(0);
    assertEquals("S007", d.code().code());
    assertTrue(d.headline().startsWith("s.scene:1:1: error["), d.headline());
  }

  @Test
  void errorsQuoteTheLineWithACaret() {
    parse("mesh sphere\nlight position=1,x,3\n");
    Diagnostic d = diagnostics.list().get(0);
    assertEquals("S005", d.code().code());
    assertEquals(2, d.position().line());
    assertEquals(18, d.position().column());
    assertTrue(d.format().endsWith("light position=1,x,3\n                     ^"), d.format());
  }

  @Test
  void unterminatedStringIsPositioned() {
    parse("mesh sphere\ntexture t = png \"a.png\n");
    Diagnostic d = diagnostics.list().get(0);
    assertEquals("S001", d.code().code());
    assertEquals(17, d.position().column());
  }

  /**
   * Each file under {@code render/bad} marks the statements it expects to be rejected with {@code #
   * expect-error: CODE} on the line above; the parser must report exactly those.
   */
  @TestFactory
  Stream<DynamicTest> badScenes() throws IOException {
    Path dir = Path.of("render-tests/src/test/resources/render/bad");
    List<Path> files;
    try (Stream<Path> list = Files.list(dir)) {
      files = list.filter(p -> p.toString().endsWith(".scene")).sorted().toList();
    }
    assertFalse(files.isEmpty());
    return files.stream()
        .map(
            file ->
                DynamicTest.dynamicTest(
                    file.getFileName().toString(),
                    () -> {
                      List<String> lines = Files.readAllLines(file);
                      List<String> expected = new ArrayList<>();
                      for (int i = 0; i < lines.size(); i++) {
                        String line = lines.get(i).strip();
                        if (!line.startsWith("# expect-error:")) continue;
                        int target = i + 1;
                        while (lines.get(target).strip().startsWith("#")) target++;
                        expected.add(
                            (target + 1)
                                + " "
                                + line.substring("# expect-error:".length()).strip());
                      }
                      Diagnostics d = new Diagnostics();
                      Scene s = new SceneParser(d).read(file);
                      assertNull(s);
                      List<String> actual =
                          d.list().stream()
                              .map(x -> x.position().line() + " " + x.code().code())
                              .toList();
                      assertEquals(
                          expected,
                          actual,
                          () ->
                              String.join(
                                  "\n", d.list().stream().map(Diagnostic::format).toList()));
                    }));
  }
}
