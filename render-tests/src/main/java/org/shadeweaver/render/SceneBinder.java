package org.shadeweaver.render;

import org.shadeweaver.source.DiagnosticCode;

import java.nio.ByteBuffer;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.shadeweaver.emit.ShaderInterface;
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;

/**
 * Gives each uniform a woven shader declares its value from a scene, generically, and packs a
 * stage's uniform block. The rules, in order:
 *
 * <ol>
 *   <li>A {@code uniform NAME = ...} statement of the scene, whatever the type; it must have as
 *       many numbers as the GLSL type holds (a {@code mat4} 16, column-major).
 *   <li>A name {@code matLight<X>2<Y>} ({@code X}: {@code O} object or {@code W} world; {@code Y}:
 *       {@code E} the projector's eye space, {@code C} its clip space, {@code T} its texture space)
 *       gets the projector's matrices: {@code matLightW2E} its view, {@code matLightW2C}
 *       {@code projection * view}, {@code matLightW2T = bias * projection * view} with
 *       {@code bias} mapping clip x, y from [-1, 1] to [0, 1] and keeping z (Vulkan depth is
 *       already 0..1), {@code O} variants times the model matrix; {@code matLightTex} (the standard
 *       library's vertex atom) is {@code matLightW2T}. The projector's projection is
 *       square (aspect 1, as the shadow map) and keeps +Y up (no flip), so {@code xy/w} of
 *       {@code matLightW2T * p} addresses both a slide (v up) and the harness's shadow map, whose
 *       row 0 is the bottom of the projector's view.
 *   <li>A matrix type with a transform code, {@code MAT4_X2Y} or {@code MAT3_X2Y}, {@code X} and
 *       {@code Y} among {@code O} (object), {@code W} (world), {@code E} (the camera's eye space:
 *       right-handed, looking down -Z) and {@code C} (clip: {@code projection * view}, Vulkan
 *       depth 0..1, Y flipped so the image is upright with a positive-height viewport, aspect
 *       from the scene's image size), is the transform from X to Y; with {@code NOR} its inverse
 *       transpose (the normal matrix). {@code MAT3} takes the upper 3x3 (for {@code NOR}, the
 *       inverse transpose of that). {@code UNI} changes nothing.
 *   <li>{@code lightPos...}: the light's position, and {@code eyePos...}: the camera's, both in
 *       the basis of the type ({@code VEC3_W_PNT} world, {@code _O_} object, {@code _E_} eye; world
 *       when none; a {@code vec4} gets w = 1); {@code lightColor}: the light's colour.
 *   <li>Anything else, or a rule whose scene statement is missing (no {@code light}, no
 *       {@code projector}), gets a default and a warning ({@link DiagnosticCode#SCENE_DEFAULTED}):
 *       identity matrices, 0.5 for float scalars, 0 for int and bool, white for colours
 *       ({@code _RGB}, alpha 1), (0, 0, 1) for unit vectors ({@code _U}), else zeros; the light
 *       defaults to position (2, 3, 2.5), colour white; the projector to the identity.
 * </ol>
 *
 * <p>Scene entries no shader reads are reported by {@link #reportUnused}.
 */
final class SceneBinder {
  private static final Pattern LIGHT_MATRIX = Pattern.compile("matLight([OW])2([ECT])");
  private static final Pattern TRANSFORM = Pattern.compile("([OWECTS])2([OWECTS])");
  static final double[] DEFAULT_LIGHT = {2, 3, 2.5};

  private final Scene scene;
  private final Diagnostics diagnostics;
  private final Set<String> used = new HashSet<>();
  private boolean lightUsed;
  private boolean projectorUsed;
  private boolean failed;
  private final Mat4 model;
  private final Mat4 view;
  private final Mat4 projection;

  SceneBinder(Scene scene, Diagnostics diagnostics) {
    this.scene = scene;
    this.diagnostics = diagnostics;
    this.model = scene.model().matrix();
    this.view = scene.camera().view();
    Scene.View c = scene.camera();
    this.projection = Mat4.perspective(c.fovDegrees(), (double) scene.width() / scene.height(),
        c.near(), c.far(), true);
  }

  boolean failed() {
    return failed;
  }

  /** The std140 block of a stage (its {@code uniformBlockSize} bytes), or null when it has none. */
  byte[] pack(ShaderInterface stage) {
    List<ShaderVariable> uniforms = stage.withRole(ShaderVariable.Role.UNIFORM);
    if (uniforms.isEmpty()) return null;
    ByteBuffer block = ByteBuffer.allocate(stage.uniformBlockSize());
    for (ShaderVariable v : uniforms) {
      Std140.Shape shape = Std140.shape(v.glslType());
      if (shape == null) {
        throw new IllegalStateException("uniform '" + v.name() + "' has type " + v.glslType()
            + ", which a std140 block here cannot hold");
      }
      double[] value = value(v, shape);
      if (value != null) Std140.put(block, v.offset(), shape, value);
    }
    return block.array();
  }

  /** The value of one uniform, in storage order; null after reporting an error. */
  double[] value(ShaderVariable v, Std140.Shape shape) {
    String name = v.name();
    Scene.UniformValue given = scene.uniforms().get(name);
    if (given != null) {
      used.add(name);
      if (given.values().length != shape.components()) {
        error(given.position(), "'" + name + "' is a " + v.glslType() + " (" + shape.components()
            + (shape.components() == 1 ? " number" : " numbers") + ") in the shader, but the scene"
            + " gives " + given.values().length);
        return null;
      }
      return given.values().clone();
    }
    if (scene.textures().containsKey(name) || (scene.shadow() != null
        && scene.shadow().name().equals(name))) {
      used.add(name);
      Position at = scene.textures().containsKey(name) ? scene.textures().get(name).position()
          : scene.shadow().position();
      error(at, "'" + name + "' is a " + v.glslType() + " uniform in the shader, not a sampler");
      return null;
    }
    if (name.equals("matLightTex") && shape.columns() > 1) {
      return matrixValue(lightMatrix("W", "T", v), shape, false);
    }
    Matcher light = LIGHT_MATRIX.matcher(name);
    if (light.matches() && shape.columns() > 1) {
      return matrixValue(lightMatrix(light.group(1), light.group(2), v), shape, false);
    }
    String[] codes = v.semanticType().split("_");
    if (codes[0].startsWith("MAT") && shape.columns() > 1) {
      for (String code : codes) {
        Matcher m = TRANSFORM.matcher(code);
        if (!m.matches()) continue;
        Mat4 t = transform(m.group(1), m.group(2));
        if (t == null) {
          return defaulted(v, shape, "no scene transform reaches basis '"
              + (isScene(m.group(1)) ? m.group(2) : m.group(1)) + "'");
        }
        return matrixValue(t, shape, has(codes, "NOR"));
      }
    }
    if (name.startsWith("lightPos") || name.startsWith("eyePos")) {
      boolean isLight = name.startsWith("lightPos");
      double[] p;
      if (isLight) {
        p = lightPosition(v);
      } else {
        p = scene.camera().eye();
      }
      String basis = basis(codes);
      if (!basis.equals("W")) {
        Mat4 t = transform("W", basis);
        if (t == null) return defaulted(v, shape, "no scene transform reaches basis '" + basis + "'");
        p = t.transformPoint(p);
      }
      return fit(p, shape, 1);
    }
    if (name.equals("lightColor")) {
      Scene.Light l = scene.light();
      lightUsed = true;
      if (l == null) {
        return defaulted(v, shape, "the scene has no 'light'");
      }
      return fit(l.color(), shape, 1);
    }
    return defaulted(v, shape, "the scene does not give it");
  }

  private double[] lightPosition(ShaderVariable v) {
    lightUsed = true;
    if (scene.light() == null) {
      diagnostics.warning(DiagnosticCode.SCENE_DEFAULTED, new Position(scene.path(), 0, 0),
          "uniform '" + v.name() + "': the scene has no 'light'; using position 2,3,2.5");
      return DEFAULT_LIGHT.clone();
    }
    return scene.light().position();
  }

  private Mat4 lightMatrix(String from, String to, ShaderVariable v) {
    projectorUsed = true;
    Scene.View p = scene.projector();
    if (p == null) {
      diagnostics.warning(DiagnosticCode.SCENE_DEFAULTED, new Position(scene.path(), 0, 0),
          "uniform '" + v.name() + "': the scene has no 'projector'; using the identity");
      return Mat4.identity();
    }
    Mat4 m = projectorMatrix(to);
    return from.equals("O") ? m.times(model) : m;
  }

  /** The projector's world-to-{@code E}, {@code C} or {@code T} (texture) matrix. */
  Mat4 projectorMatrix(String to) {
    Scene.View p = scene.projector();
    Mat4 v = p.view();
    if (to.equals("E")) return v;
    Mat4 clip = Mat4.perspective(p.fovDegrees(), 1, p.near(), p.far(), false).times(v);
    if (to.equals("C")) return clip;
    Mat4 bias = Mat4.rows(0.5, 0, 0, 0.5, 0, 0.5, 0, 0.5, 0, 0, 1, 0, 0, 0, 0, 1);
    return bias.times(clip);
  }

  /** The transform from basis {@code from} to basis {@code to}, or null for T or S. */
  Mat4 transform(String from, String to) {
    if (!isScene(from) || !isScene(to)) return null;
    if (from.equals(to)) return Mat4.identity();
    return fromWorld(to).times(toWorld(from));
  }

  private static boolean isScene(String basis) {
    return "OWEC".contains(basis) && basis.length() == 1;
  }

  private Mat4 toWorld(String basis) {
    return switch (basis) {
      case "O" -> model;
      case "W" -> Mat4.identity();
      case "E" -> view.inverse();
      default -> projection.times(view).inverse();
    };
  }

  private Mat4 fromWorld(String basis) {
    return switch (basis) {
      case "O" -> model.inverse();
      case "W" -> Mat4.identity();
      case "E" -> view;
      default -> projection.times(view);
    };
  }

  private static double[] matrixValue(Mat4 m, Std140.Shape shape, boolean normal) {
    if (shape.columns() == 4) return (normal ? m.inverseTranspose() : m).columnMajor();
    Mat4 linear = m.linearPart();
    if (normal) linear = linear.inverseTranspose();
    double[] all = linear.columnMajor();
    int n = shape.columns();
    double[] out = new double[n * n];
    for (int col = 0; col < n; col++) {
      for (int row = 0; row < n; row++) out[col * n + row] = all[col * 4 + row];
    }
    return out;
  }

  /** A vector fitted to the shape: truncated, or extended with {@code last} then zeros. */
  private static double[] fit(double[] v, Std140.Shape shape, double last) {
    double[] out = new double[shape.components()];
    for (int i = 0; i < out.length; i++) {
      out[i] = i < v.length ? v[i] : i == v.length ? last : 0;
    }
    return out;
  }

  private double[] defaulted(ShaderVariable v, Std140.Shape shape, String why) {
    double[] value = defaultValue(v, shape);
    diagnostics.warning(DiagnosticCode.SCENE_DEFAULTED, new Position(scene.path(), 0, 0),
        "uniform '" + v.name() + "' (" + v.semanticType() + "): " + why + "; using "
            + describe(value, shape));
    return value;
  }

  /** The documented default of a uniform the scene does not give. */
  static double[] defaultValue(ShaderVariable v, Std140.Shape shape) {
    String[] codes = v.semanticType().split("_");
    double[] out = new double[shape.components()];
    if (shape.columns() > 1) {
      for (int i = 0; i < shape.columns(); i++) out[i * shape.rows() + i] = 1;
    } else if (has(codes, "RGB")) {
      java.util.Arrays.fill(out, 1);
    } else if (shape.components() == 1) {
      out[0] = shape.scalar() == 'f' ? 0.5 : 0;
    } else if (has(codes, "U")) {
      out[2 < out.length ? 2 : out.length - 1] = 1;
    }
    return out;
  }

  private static String describe(double[] value, Std140.Shape shape) {
    if (shape.columns() > 1) return "the identity";
    StringBuilder out = new StringBuilder();
    for (int i = 0; i < value.length; i++) {
      double d = value[i];
      out.append(i == 0 ? "" : ",").append(d == Math.rint(d) ? Long.toString((long) d)
          : Double.toString(d));
    }
    return out.toString();
  }

  private static boolean has(String[] codes, String code) {
    for (String c : codes) if (c.equals(code)) return true;
    return false;
  }

  private static String basis(String[] codes) {
    for (String c : codes) if (c.length() == 1 && "TOWECS".contains(c)) return c;
    return "W";
  }

  void markUsed(String name) {
    used.add(name);
  }

  void markProjectorUsed() {
    projectorUsed = true;
  }

  /** Warns about each scene entry no stage read. */
  void reportUnused() {
    for (Scene.UniformValue u : scene.uniforms().values()) {
      if (!used.contains(u.name())) {
        diagnostics.warning(DiagnosticCode.SCENE_UNUSED, u.position(), "no shader reads uniform '"
            + u.name() + "'");
      }
    }
    for (Scene.TextureSpec t : scene.textures().values()) {
      if (!used.contains(t.name())) {
        diagnostics.warning(DiagnosticCode.SCENE_UNUSED, t.position(), "no shader reads texture '"
            + t.name() + "'");
      }
    }
    if (scene.shadow() != null && !used.contains(scene.shadow().name())) {
      diagnostics.warning(DiagnosticCode.SCENE_UNUSED, scene.shadow().position(),
          "no shader reads shadow map '" + scene.shadow().name() + "'");
    }
    if (scene.light() != null && !lightUsed) {
      diagnostics.warning(DiagnosticCode.SCENE_UNUSED, scene.light().at(),
          "no shader reads the light (lightPos..., lightColor)");
    }
    if (scene.projector() != null && !projectorUsed) {
      diagnostics.warning(DiagnosticCode.SCENE_UNUSED, scene.projector().position(),
          "no shader reads the projector (matLight..., a shadow map)");
    }
  }

  void error(Position at, String message) {
    failed = true;
    diagnostics.error(DiagnosticCode.SCENE_TYPE_MISMATCH, at, message);
  }
}
