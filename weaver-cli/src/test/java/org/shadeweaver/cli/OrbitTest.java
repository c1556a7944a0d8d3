package org.shadeweaver.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import org.shadeweaver.render.Scene;

/** The preview's camera orbit: turns about the target, keeps the distance, zooms, clamps. */
class OrbitTest {
  private static final Scene.View CAMERA =
      new Scene.View(
          new double[] {0, 0, 4},
          new double[] {0, 0, 0},
          new double[] {0, 1, 0},
          40,
          0.1,
          50,
          null);

  @Test
  void noOrbitIsTheScenesCamera() {
    assertArrayEquals(new double[] {0, 0, 4}, Orbit.NONE.apply(CAMERA).eye(), 1e-12);
  }

  @Test
  void draggingRightTurnsTheEyeAboutTheUpAxisAtTheSameDistance() {
    // 157 pixels is about a quarter turn: the eye goes from +Z to -X (the view turns right).
    double[] eye = Orbit.NONE.drag(Math.PI / 2 / 0.01, 0).apply(CAMERA).eye();
    assertArrayEquals(new double[] {-4, 0, 0}, eye, 1e-9);
  }

  @Test
  void draggingDownLiftsTheEyeButNeverOverTheTop() {
    double[] eye = Orbit.NONE.drag(0, 10_000).apply(CAMERA).eye();
    assertEquals(4 * Math.sin(1.5), eye[1], 1e-9);
    assertEquals(4, Math.sqrt(eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]), 1e-9);
  }

  @Test
  void scrollingAwayComesCloserWithinLimits() {
    assertArrayEquals(
        new double[] {0, 0, 4 * 0.81}, Orbit.NONE.scroll(2).apply(CAMERA).eye(), 1e-9);
    assertEquals(0.05, Orbit.NONE.scroll(1000).zoom(), 1e-12);
    assertEquals(20, Orbit.NONE.scroll(-1000).zoom(), 1e-12);
  }
}
