package org.shadeweaver.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.space.SpaceModel;

/** The {@code unitary} statement, and the scene holding the transforms it declares to be rigid. */
class SceneSpacesTest {
  private final Diagnostics diagnostics = new Diagnostics();

  private Scene parse(String text) {
    return new SceneParser(diagnostics).parse(new SourceFile("s.scene", text), Path.of("."));
  }

  @Test
  void aRigidSceneKeepsItsDeclaration() {
    Scene s =
        parse(
            """
        mesh sphere
        model translate=1,2,3 rotate=10,20,30
        camera eye=1,2,5 target=0,0.5,0
        unitary O2W,W2E
        """);
    assertNotNull(s, () -> diagnostics.list().toString());
    assertEquals(List.of(), diagnostics.list());
    assertEquals(List.of("O2W", "W2E"), List.copyOf(s.unitaryCodes()));
    assertEquals(4, s.unitary().get(1).position().line());
    assertEquals(13, s.unitary().get(1).position().column());
    SpaceModel m = SceneSpaces.declared(s, null, diagnostics);
    assertEquals(Set.of("O2W", "W2O", "W2E", "E2W"), m.unitary());
  }

  @Test
  void blanksMaySeparateCodes() {
    Scene s = parse("mesh sphere\nunitary O2W, W2E T2O\n");
    assertNotNull(s, () -> diagnostics.list().toString());
    assertEquals(List.of("O2W", "W2E", "T2O"), List.copyOf(s.unitaryCodes()));
    assertEquals(14, s.unitary().get(1).position().column());
  }

  @Test
  void noStatementDeclaresNothing() {
    Scene s = parse("mesh sphere\nmodel scale=3\n");
    assertNotNull(s);
    assertEquals(SpaceModel.safe(), SceneSpaces.declared(s, null, diagnostics));
  }

  @Test
  void aScaledModelBreaksO2WAtTheCode() {
    Scene s = parse("mesh sphere\nmodel scale=2 rotate=0,45,0\nunitary W2E,O2W\n");
    assertNull(s);
    Diagnostic d = diagnostics.list().get(0);
    assertEquals(1, diagnostics.list().size(), () -> diagnostics.list().toString());
    assertEquals(DiagnosticCode.SCENE_BAD_VALUE, d.code());
    assertEquals(3, d.position().line());
    assertEquals(13, d.position().column());
    assertTrue(d.message().contains("the model transform (line 2) is not rigid"), d.message());
  }

  @Test
  void aSmallNonUniformScaleIsCaught() {
    // R^T R = S^2 whatever the rotation: 1.0001 squared is 2e-4 off, over the 1e-5 allowed.
    assertNull(parse("mesh sphere\nmodel scale=1,1.0001,1 rotate=30,0,0\nunitary O2E\n"));
    assertEquals(1, diagnostics.errorCount());
  }

  @Test
  void mirrorsAndTinyRoundingAreRigid() {
    assertNotNull(
        parse("mesh sphere\nmodel scale=-1,1,1 rotate=33,12,-70\nunitary O2W\n"),
        () -> diagnostics.list().toString());
    assertNotNull(parse("mesh sphere\nmodel scale=1.000001\nunitary W2O\n"));
    assertEquals(0, diagnostics.errorCount(), () -> diagnostics.list().toString());
  }

  @Test
  void transformsThatSkipALinkCheckEveryLinkOnTheWay() {
    // O2E crosses the model and the view; W2E does not touch the model.
    assertNull(parse("mesh sphere\nmodel scale=0.5\nunitary O2E\n"));
    assertEquals(1, diagnostics.errorCount());
    assertNotNull(parse("mesh sphere\nmodel scale=0.5\nunitary W2E\n"));
    assertNotNull(parse("mesh torus\nunitary T2E\n"), () -> diagnostics.list().toString());
    assertEquals(1, diagnostics.errorCount());
  }

  @Test
  void theCommandLineWinsAndIsHeldToTheSceneToo() {
    Scene rigid = parse("mesh sphere\nunitary O2W\n");
    SpaceModel m = SceneSpaces.declared(rigid, Set.of("W2E"), diagnostics);
    assertEquals(Set.of("W2E", "E2W"), m.unitary());
    assertEquals(SpaceModel.safe(), SceneSpaces.declared(rigid, Set.of(), diagnostics));
    Scene scaled = parse("mesh sphere\n\nmodel scale=1,3,1\n");
    assertNull(SceneSpaces.declared(scaled, Set.of("W2E", "O2W"), diagnostics));
    Diagnostic d = diagnostics.list().get(0);
    assertEquals(3, d.position().line(), "at the model statement that breaks it");
    assertTrue(d.message().startsWith("--unitary O2W: "), d.message());
    assertNull(SceneSpaces.declared(rigid, Set.of("O2C"), diagnostics));
    assertEquals(2, diagnostics.errorCount());
  }

  @Test
  void deviationMeasuresScaleAndShear() {
    assertTrue(SceneSpaces.deviation(Mat4.rotationX(37).times(Mat4.rotationY(-12))) < 1e-12);
    assertEquals(3, SceneSpaces.deviation(Mat4.scaling(1, 2, 1)), 1e-12);
    Mat4 shear = Mat4.rows(1, 0.1, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
    assertEquals(0.1, SceneSpaces.deviation(shear), 0.011);
  }
}
