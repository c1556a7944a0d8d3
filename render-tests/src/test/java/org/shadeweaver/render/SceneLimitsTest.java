package org.shadeweaver.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;

/**
 * Scene values past float or making degenerate geometry are positioned errors before anything is
 * built (the bad scenes {@code float-range}, {@code tiny-sizes}, {@code singular} and {@code
 * singular-together} list one of each); here the positions and messages, and the edges that pass.
 */
class SceneLimitsTest {
  private final Diagnostics diagnostics = new Diagnostics();

  private Scene parse(String text) {
    return new SceneParser(diagnostics).parse(new SourceFile("s.scene", text), Path.of("."));
  }

  private Diagnostic only() {
    assertEquals(1, diagnostics.list().size(), diagnostics.list().toString());
    Diagnostic d = diagnostics.list().get(0);
    assertEquals("S005", d.code().code());
    return d;
  }

  @Test
  void aNumberBeyondFloatIsAnErrorAtItsComponent() {
    assertNull(parse("mesh sphere\nlight position=0,1e39,0\n"));
    Diagnostic d = only();
    assertEquals(2, d.position().line());
    assertEquals("light position=0,".length() + 1, d.position().column());
    assertTrue(d.message().contains("beyond float range"), d.message());
  }

  @Test
  void theLargestFloatAndTheSmallestNormalPass() {
    Scene s =
        parse(
            "mesh sphere radius="
                + Float.MIN_NORMAL
                + "\nuniform big = "
                + Float.MAX_VALUE
                + ",-"
                + Float.MAX_VALUE
                + "\n");
    assertNotNull(s, diagnostics.list().toString());
  }

  @Test
  void aSizeFloatRoundsToZeroIsAnError() {
    assertNull(parse("mesh cube size=1e-40\n"));
    assertTrue(only().message().contains("smallest normal float"));
  }

  @Test
  void aScaleFloatRoundsToZeroIsAnError() {
    assertNull(parse("mesh cube\nmodel scale=1,-1e-40,1\n"));
    assertTrue(only().message().contains("zero in float"));
  }

  @Test
  void nearAndFarTheSameFloatIsAnError() {
    assertNull(parse("mesh cube\ncamera near=1 far=1.00000001\n"));
    Diagnostic d = only();
    assertEquals(2, d.position().line());
    assertTrue(d.message().contains("same float"), d.message());
  }

  @Test
  void aModelWhoseInverseOverflowsIsSingular() {
    assertNull(parse("mesh cube\nmodel translate=1e10,0,0 scale=1e-30\n"));
    Diagnostic d = only();
    assertEquals(2, d.position().line());
    assertTrue(d.message().contains("O2W") && d.message().contains("W2O"), d.message());
  }

  @Test
  void aProjectionThatOverflowsIsAnErrorAtTheCamera() {
    assertNull(parse("mesh cube\ncamera fov=1e-37\n"));
    assertTrue(only().message().contains("E2C"));
  }

  @Test
  void aModelAndCameraFineAloneButOverflowingTogetherAreReportedAtTheModel() {
    assertNull(parse("mesh cube\nmodel scale=1e38\ncamera fov=10\n"));
    Diagnostic d = only();
    assertEquals(2, d.position().line());
    assertTrue(d.message().contains("O2C"), d.message());
  }

  /** The count checked before building is the count built, for every kind. */
  @Test
  void theVertexCountCheckedIsTheCountBuilt() {
    for (String mesh :
        List.of(
            "sphere segments=5 rings=3",
            "torus segments=4 rings=6",
            "plane segments=3",
            "cube",
            "teapot subdivisions=2")) {
      Scene s = parse("mesh " + mesh + "\n");
      assertNotNull(s, mesh);
      assertEquals(
          MeshBuilder.of(s.mesh()).vertexCount(),
          s.mesh().kind().vertexCount(s.mesh().parameters()),
          mesh);
    }
  }

  @Test
  void aMeshOverTheVertexLimitIsRefusedBeforeItIsBuilt() {
    long start = System.nanoTime();
    assertNull(parse("mesh teapot subdivisions=4096\nunitary T2O\n"));
    assertTrue(only().message().contains("vertices, over the limit"));
    assertTrue(System.nanoTime() - start < 2_000_000_000L, "refused without building");
    assertNotNull(parse("mesh sphere segments=1023 rings=1023\n"));
  }

  @Test
  void bumpsThatWouldTakeHoursAreRefusedAndTheDefaultsPass() {
    assertNull(parse("mesh cube\ntexture h = bumps size=4096 count=4096 radius=100\n"));
    assertTrue(only().message().contains("texel updates"));
    assertTrue(TextureGenerator.bumpWork(256, 40, 0.08) < 1e6);
    assertTrue(TextureGenerator.bumpWork(4096, 4096, 0.02) < TextureGenerator.MAX_BUMP_WORK);
  }

  @Test
  void largeButRepresentableScenesPass() {
    assertNotNull(
        parse("mesh cube size=1e-30\nmodel scale=1e30 translate=1e20,0,0\ncamera eye=0,0,1e10\n"),
        diagnostics.list().toString());
    assertTrue(SceneGeometry.fitsFloat(Mat4.scaling(1e38, 1e38, 1e38)));
    assertTrue(!SceneGeometry.fitsFloat(Mat4.scaling(1e39, 1, 1)));
  }
}
