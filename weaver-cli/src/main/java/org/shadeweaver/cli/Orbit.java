package org.shadeweaver.cli;

import org.shadeweaver.render.Scene;

/**
 * The preview's camera: the scene's camera turned about its target by a yaw (about the up axis) and
 * a pitch (toward the up axis), and its distance to the target scaled by a zoom factor. A value, so
 * each mouse event makes a new one and the scene's own camera is never changed.
 *
 * @param yaw radians, positive to the right of the scene's eye as the camera sees it
 * @param pitch radians, kept within (-1.5, 1.5) so the eye never reaches the up axis
 * @param zoom the distance's factor, within [0.05, 20]
 */
record Orbit(double yaw, double pitch, double zoom) {
  /** The scene's own camera. */
  static final Orbit NONE = new Orbit(0, 0, 1);

  /** Radians per pixel dragged. */
  private static final double RADIANS_PER_PIXEL = 0.01;

  /** The distance's factor per scroll step (toward the target when scrolled away from the user). */
  private static final double ZOOM_PER_STEP = 0.9;

  /** Dragged {@code dx}, {@code dy} pixels: right turns the eye to the right, down lifts it. */
  Orbit drag(double dx, double dy) {
    double p = Math.max(-1.5, Math.min(1.5, pitch + dy * RADIANS_PER_PIXEL));
    return new Orbit(yaw - dx * RADIANS_PER_PIXEL, p, zoom);
  }

  /** Scrolled {@code steps}; positive steps come closer. */
  Orbit scroll(double steps) {
    return new Orbit(
        yaw, pitch, Math.max(0.05, Math.min(20, zoom * Math.pow(ZOOM_PER_STEP, steps))));
  }

  /**
   * The camera seen from this orbit: the eye's offset from the target in the frame of the scene's
   * view (right, up, back), turned by yaw and pitch and scaled by zoom.
   */
  Scene.View apply(Scene.View camera) {
    double[] t = camera.target();
    double[] back = minus(camera.eye(), t);
    double distance = length(back);
    if (distance == 0) return camera;
    double[] b = scale(back, 1 / distance);
    double[] right = normalize(cross(camera.up(), b));
    double[] up = cross(b, right);
    // Spherical coordinates about the scene's own view: yaw about up, then pitch toward up.
    double cy = Math.cos(yaw);
    double sy = Math.sin(yaw);
    double cp = Math.cos(pitch);
    double sp = Math.sin(pitch);
    double[] dir = new double[3];
    for (int i = 0; i < 3; i++) dir[i] = cp * (cy * b[i] + sy * right[i]) + sp * up[i];
    double[] eye = new double[3];
    for (int i = 0; i < 3; i++) eye[i] = t[i] + dir[i] * distance * zoom;
    return new Scene.View(
        eye,
        t.clone(),
        camera.up().clone(),
        camera.fovDegrees(),
        camera.near(),
        camera.far(),
        camera.position());
  }

  private static double[] minus(double[] a, double[] b) {
    return new double[] {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  }

  private static double[] scale(double[] a, double s) {
    return new double[] {a[0] * s, a[1] * s, a[2] * s};
  }

  private static double length(double[] a) {
    return Math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  }

  private static double[] normalize(double[] a) {
    double l = length(a);
    return l == 0 ? new double[] {1, 0, 0} : scale(a, 1 / l);
  }

  private static double[] cross(double[] a, double[] b) {
    return new double[] {
      a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]
    };
  }
}
