package org.shadeweaver.render;

import java.util.ArrayList;
import java.util.List;
import org.shadeweaver.source.Position;

/**
 * The degenerate-geometry checks of a parsed scene, run before anything is built: every matrix the
 * renderer can bind (object, world, eye and clip space both ways, the projector's) must be
 * invertible and finite in float, since shaders read them as floats. Each value is within float
 * range on its own ({@link SceneParser} checks that), but a tiny scale has a huge inverse, a tiny
 * field of view a huge projection, and 1e20 times 1e20 overflows.
 */
final class SceneGeometry {
  private SceneGeometry() {}

  /** One problem, where to report it. */
  record Problem(Position position, String message) {}

  /** Everything wrong with {@code scene}'s transforms; empty when every matrix is usable. */
  static List<Problem> problems(Scene scene) {
    List<Problem> out = new ArrayList<>();
    Mat4 model = scene.model().matrix();
    Scene.View c = scene.camera();
    Mat4 view = c.view();
    Mat4 projection =
        Mat4.perspective(
            c.fovDegrees(), (double) scene.width() / scene.height(), c.near(), c.far(), true);
    Position modelAt = scene.model().position();
    Position cameraAt = c.position();
    check("the model transform", "O2W", model, modelAt, out);
    check("the camera's view", "W2E", view, cameraAt, out);
    check("the camera's projection", "E2C", projection, cameraAt, out);
    check(
        "the camera's view and projection together", "W2C", projection.times(view), cameraAt, out);
    if (out.isEmpty()) {
      // Both fine alone, together they may still overflow (a huge model far from a huge camera).
      Position at = modelAt != null ? modelAt : cameraAt;
      check(
          "the model transform with the camera's",
          "O2C",
          projection.times(view).times(model),
          at,
          out);
      check("the model transform with the camera's view", "O2E", view.times(model), at, out);
    }
    Scene.View p = scene.projector();
    if (p != null) {
      Mat4 clip = Mat4.perspective(p.fovDegrees(), 1, p.near(), p.far(), false).times(p.view());
      check("the projector's view", "W2E", p.view(), p.position(), out);
      check("the projector's view and projection", "W2C", clip, p.position(), out);
    }
    return out;
  }

  /**
   * Reports {@code m} unless it and its inverse are finite in float; nothing for a default
   * statement, and one problem a statement (its products would repeat it).
   */
  private static void check(String what, String code, Mat4 m, Position at, List<Problem> out) {
    if (at == null) return;
    for (Problem p : out) if (p.position().equals(at)) return;
    String inverse = code.charAt(2) + "2" + code.charAt(0);
    if (!fitsFloat(m)) {
      out.add(
          new Problem(
              at,
              what
                  + " ("
                  + code
                  + ") has an entry beyond float range; shaders would read infinities"));
      return;
    }
    Mat4 inv;
    try {
      inv = m.inverse();
    } catch (IllegalStateException singular) {
      inv = null;
    }
    if (inv == null || !fitsFloat(inv)) {
      out.add(
          new Problem(
              at,
              what
                  + " ("
                  + code
                  + ") is singular in float: its inverse ("
                  + inverse
                  + ", and the normal matrix) has an entry beyond float range or none exists"));
    }
  }

  /** Whether every entry is a finite float. */
  static boolean fitsFloat(Mat4 m) {
    for (int row = 0; row < 4; row++) {
      for (int col = 0; col < 4; col++) {
        double d = m.get(row, col);
        if (!Float.isFinite((float) d)) return false;
      }
    }
    return true;
  }
}
