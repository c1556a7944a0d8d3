package org.shadeweaver.render;

import java.nio.ByteBuffer;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.shadeweaver.emit.ShaderInterface;
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.host.HostExpression;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;

/**
 * Gives each uniform a woven shader declares its value from a scene, generically, and packs a
 * stage's uniform block. The rules, in order:
 *
 * <ol>
 *   <li>A {@code uniform NAME = ...} statement of the scene, whatever the type; it must have as
 *       many numbers as the GLSL type holds (a {@code mat4} 16, column-major).
 *   <li>The first row of the {@link Source} table whose semantic type fits, where the type alone
 *       cannot tell two scene values apart, also by name:
 *       <ul>
 *         <li>{@link Source#PROJECTOR_MATRIX}: a matrix named {@code matLight<X>2<Y>} ({@code X}:
 *             {@code O} object or {@code W} world; {@code Y}: {@code E} the projector's eye space,
 *             {@code C} its clip space, {@code T} its texture space) gets the projector's matrices:
 *             {@code matLightW2E} its view, {@code matLightW2C} {@code projection * view}, {@code
 *             matLightW2T = bias * projection * view} with {@code bias} mapping clip x, y from [-1,
 *             1] to [0, 1] and keeping z (Vulkan depth is already 0..1), {@code O} variants times
 *             the model matrix; {@code matLightTex} (the standard library's vertex atom) is {@code
 *             matLightW2T}. The projector's projection is square (aspect 1, as the shadow map) and
 *             keeps +Y up (no flip), so {@code xy/w} of {@code matLightW2T * p} addresses both a
 *             slide (v up) and the harness's shadow map, whose row 0 is the bottom of the
 *             projector's view.
 *         <li>{@link Source#TRANSFORM}: a matrix type with a transform code, {@code MAT4_X2Y} or
 *             {@code MAT3_X2Y}, {@code X} and {@code Y} among {@code O} (object), {@code W}
 *             (world), {@code E} (the camera's eye space: right-handed, looking down -Z) and {@code
 *             C} (clip: {@code projection * view}, Vulkan depth 0..1, Y flipped so the image is
 *             upright with a positive-height viewport, aspect from the scene's image size), is the
 *             transform from X to Y; with {@code NOR} its inverse transpose (the normal matrix).
 *             {@code MAT3} takes the upper 3x3 (for {@code NOR}, the inverse transpose of that).
 *             {@code UNI} changes nothing.
 *         <li>{@link Source#LIGHT_POSITION} and {@link Source#EYE_POSITION}: a point ({@code _PNT})
 *             vector named {@code lightPos...} is the light's position, one named {@code eyePos...}
 *             the camera's, both in the basis of the type ({@code VEC3_W_PNT} world, {@code _O_}
 *             object, {@code _E_} eye; world when none; a {@code vec4} gets w = 1).
 *         <li>{@link Source#LIGHT_COLOR}: a colour ({@code _RGB}) vector named {@code lightColor}
 *             is the light's colour.
 *       </ul>
 *   <li>Anything else, or a rule whose scene statement is missing (no {@code light}, no {@code
 *       projector}), gets a default and a warning ({@link DiagnosticCode#SCENE_DEFAULTED}):
 *       identity matrices, 0.5 for float scalars, 0 for int and bool, white for colours ({@code
 *       _RGB}, alpha 1), (0, 0, 1) for unit vectors ({@code _U}), else zeros; the light defaults to
 *       position (2, 3, 2.5), colour white; the projector to the identity.
 * </ol>
 *
 * <p>Scene entries no shader reads are reported by {@link #reportUnused}.
 */
final class SceneBinder {
  /**
   * Where a uniform the scene does not name gets its value. The semantic type picks the row; a name
   * pattern is there only where the standard library's types cannot tell scene values apart: the
   * light's and the camera's positions are both {@code VEC3_W_PNT}, the light's colour is a {@code
   * VEC3_RGB} like every material colour, and {@code matLightTex} is a bare {@code MAT4} (no basis
   * code names the projector's spaces).
   */
  enum Source {
    PROJECTOR_MATRIX("matLight(?:([OW])2([ECT])|Tex)") {
      @Override
      boolean fits(UniformType type, org.shadeweaver.emit.Std140.Shape shape) {
        return type.isMatrix() && shape.columns() > 1;
      }

      @Override
      double[] value(
          SceneBinder b,
          ShaderVariable v,
          UniformType type,
          org.shadeweaver.emit.Std140.Shape shape,
          Matcher name) {
        String from = name.group(1) == null ? "W" : name.group(1);
        String to = name.group(2) == null ? "T" : name.group(2);
        return matrixValue(b.lightMatrix(from, to, v), shape, false);
      }
    },
    TRANSFORM(null) {
      @Override
      boolean fits(UniformType type, org.shadeweaver.emit.Std140.Shape shape) {
        return type.isMatrix() && shape.columns() > 1 && type.transform() != null;
      }

      @Override
      double[] value(
          SceneBinder b,
          ShaderVariable v,
          UniformType type,
          org.shadeweaver.emit.Std140.Shape shape,
          Matcher name) {
        String from = type.transform().substring(0, 1);
        String to = type.transform().substring(2);
        Mat4 t = b.transform(from, to);
        if (t == null) {
          return b.defaulted(
              v, shape, "no scene transform reaches basis '" + (isScene(from) ? to : from) + "'");
        }
        return matrixValue(t, shape, type.has("NOR"));
      }
    },
    LIGHT_POSITION("lightPos.*") {
      @Override
      boolean fits(UniformType type, org.shadeweaver.emit.Std140.Shape shape) {
        return type.isPoint();
      }

      @Override
      double[] value(
          SceneBinder b,
          ShaderVariable v,
          UniformType type,
          org.shadeweaver.emit.Std140.Shape shape,
          Matcher name) {
        return b.point(b.lightPosition(v), v, type, shape);
      }
    },
    EYE_POSITION("eyePos.*") {
      @Override
      boolean fits(UniformType type, org.shadeweaver.emit.Std140.Shape shape) {
        return type.isPoint();
      }

      @Override
      double[] value(
          SceneBinder b,
          ShaderVariable v,
          UniformType type,
          org.shadeweaver.emit.Std140.Shape shape,
          Matcher name) {
        return b.point(b.scene.camera().eye(), v, type, shape);
      }
    },
    LIGHT_COLOR("lightColor") {
      @Override
      boolean fits(UniformType type, org.shadeweaver.emit.Std140.Shape shape) {
        return type.isColor();
      }

      @Override
      double[] value(
          SceneBinder b,
          ShaderVariable v,
          UniformType type,
          org.shadeweaver.emit.Std140.Shape shape,
          Matcher name) {
        b.lightUsed = true;
        if (b.scene.light() == null) return b.defaulted(v, shape, "the scene has no 'light'");
        return fit(b.scene.light().color(), shape, 1);
      }
    };

    private final Pattern name;

    Source(String name) {
      this.name = name == null ? null : Pattern.compile(name);
    }

    /** Whether a uniform of this semantic type and storage shape can take this row's value. */
    abstract boolean fits(UniformType type, org.shadeweaver.emit.Std140.Shape shape);

    /** The value in storage order; a default (with a warning) when the scene lacks it. */
    abstract double[] value(
        SceneBinder b,
        ShaderVariable v,
        UniformType type,
        org.shadeweaver.emit.Std140.Shape shape,
        Matcher name);

    /** The name's match when this row applies to the uniform, else null. */
    Matcher match(ShaderVariable v, UniformType type, org.shadeweaver.emit.Std140.Shape shape) {
      if (!fits(type, shape)) return null;
      Matcher m = (name == null ? ANY : name).matcher(v.name());
      return m.matches() ? m : null;
    }

    private static final Pattern ANY = Pattern.compile(".*");
  }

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
    this.projection =
        Mat4.perspective(
            c.fovDegrees(), (double) scene.width() / scene.height(), c.near(), c.far(), true);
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
      org.shadeweaver.emit.Std140.Shape shape = Std140.shape(v.glslType());
      if (shape == null) {
        throw new IllegalStateException(
            "uniform '"
                + v.name()
                + "' has type "
                + v.glslType()
                + ", which a std140 block here cannot hold");
      }
      double[] value = stage.derived().containsKey(v.name()) ? hostValue(stage, v) : null;
      if (value == null) value = value(v, shape);
      if (value != null) Std140.put(block, v.offset(), shape, value);
    }
    return block.array();
  }

  /**
   * A uniform the host computes from others (an atom body's work on uniforms alone, moved out of
   * the shader): its expression evaluated in double precision on the values of its inputs, bound as
   * any uniform is (the inputs need not be declared by the shader). Null when the derivation is not
   * an expression the host evaluates (a coercion path, bound by its type instead) or an input had
   * no value.
   */
  private double[] hostValue(ShaderInterface stage, ShaderVariable v) {
    HostExpression e = HostExpression.parse(stage.derived().get(v.name()));
    if (e == null || !HostExpression.hostComputable(e.root(), stage.hostInputs().keySet())) {
      return null;
    }
    boolean[] missing = {false};
    double[] out =
        HostExpression.evaluate(
            e.root(),
            name -> {
              double[] x = hostInput(stage, name);
              if (x == null) missing[0] = true;
              return x == null ? new double[] {0} : x;
            });
    return missing[0] || out.length != Std140.shape(v.glslType()).components() ? null : out;
  }

  private double[] hostInput(ShaderInterface stage, String name) {
    ShaderVariable declared = stage.variable(name);
    if (declared == null) {
      String type = stage.hostInputs().get(name);
      declared =
          new ShaderVariable(
              name,
              ShaderVariable.Role.UNIFORM,
              type,
              storageOf(type),
              List.of(),
              -1,
              -1,
              -1,
              false);
    }
    org.shadeweaver.emit.Std140.Shape shape = Std140.shape(declared.glslType());
    return shape == null ? null : value(declared, shape);
  }

  /** The GLSL type of a float scalar or vector semantic type, from its kind. */
  private static String storageOf(String semanticType) {
    String kind = semanticType.split("_", 2)[0];
    return switch (kind) {
      case "FLOAT" -> "float";
      case "VEC2" -> "vec2";
      case "VEC3" -> "vec3";
      case "VEC4" -> "vec4";
      default -> kind.toLowerCase(java.util.Locale.ROOT);
    };
  }

  /** The value of one uniform, in storage order; null after reporting an error. */
  double[] value(ShaderVariable v, org.shadeweaver.emit.Std140.Shape shape) {
    String name = v.name();
    Scene.UniformValue given = scene.uniforms().get(name);
    if (given != null) {
      used.add(name);
      if (given.values().length != shape.components()) {
        error(
            given.position(),
            "'"
                + name
                + "' is a "
                + v.glslType()
                + " ("
                + shape.components()
                + (shape.components() == 1 ? " number" : " numbers")
                + ") in the shader, but the scene"
                + " gives "
                + given.values().length);
        return null;
      }
      return given.values().clone();
    }
    if (scene.textures().containsKey(name)
        || (scene.shadow() != null && scene.shadow().name().equals(name))) {
      used.add(name);
      Position at =
          scene.textures().containsKey(name)
              ? scene.textures().get(name).position()
              : scene.shadow().position();
      error(at, "'" + name + "' is a " + v.glslType() + " uniform in the shader, not a sampler");
      return null;
    }
    UniformType type = UniformType.of(v.semanticType());
    for (Source source : Source.values()) {
      Matcher m = source.match(v, type, shape);
      if (m != null) return source.value(this, v, type, shape, m);
    }
    return defaulted(v, shape, "the scene does not give it");
  }

  /** A scene point (world space) in the basis of the uniform's type, w = 1 for a vec4. */
  private double[] point(
      double[] world, ShaderVariable v, UniformType type, org.shadeweaver.emit.Std140.Shape shape) {
    String basis = type.basis();
    double[] p = world;
    if (!basis.equals("W")) {
      Mat4 t = transform("W", basis);
      if (t == null) return defaulted(v, shape, "no scene transform reaches basis '" + basis + "'");
      p = t.transformPoint(p);
    }
    return fit(p, shape, 1);
  }

  private double[] lightPosition(ShaderVariable v) {
    lightUsed = true;
    if (scene.light() == null) {
      diagnostics.warning(
          DiagnosticCode.SCENE_DEFAULTED,
          new Position(scene.path(), 0, 0),
          "uniform '" + v.name() + "': the scene has no 'light'; using position 2,3,2.5");
      return DEFAULT_LIGHT.clone();
    }
    return scene.light().position();
  }

  private Mat4 lightMatrix(String from, String to, ShaderVariable v) {
    projectorUsed = true;
    Scene.View p = scene.projector();
    if (p == null) {
      diagnostics.warning(
          DiagnosticCode.SCENE_DEFAULTED,
          new Position(scene.path(), 0, 0),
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

  private static double[] matrixValue(
      Mat4 m, org.shadeweaver.emit.Std140.Shape shape, boolean normal) {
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
  private static double[] fit(double[] v, org.shadeweaver.emit.Std140.Shape shape, double last) {
    double[] out = new double[shape.components()];
    for (int i = 0; i < out.length; i++) {
      out[i] = i < v.length ? v[i] : i == v.length ? last : 0;
    }
    return out;
  }

  private double[] defaulted(
      ShaderVariable v, org.shadeweaver.emit.Std140.Shape shape, String why) {
    double[] value = defaultValue(v, shape);
    diagnostics.warning(
        DiagnosticCode.SCENE_DEFAULTED,
        new Position(scene.path(), 0, 0),
        "uniform '"
            + v.name()
            + "' ("
            + v.semanticType()
            + "): "
            + why
            + "; using "
            + describe(value, shape));
    return value;
  }

  /** The documented default of a uniform the scene does not give. */
  static double[] defaultValue(ShaderVariable v, org.shadeweaver.emit.Std140.Shape shape) {
    UniformType type = UniformType.of(v.semanticType());
    double[] out = new double[shape.components()];
    if (shape.columns() > 1) {
      for (int i = 0; i < shape.columns(); i++) out[i * shape.rows() + i] = 1;
    } else if (type.has("RGB")) {
      java.util.Arrays.fill(out, 1);
    } else if (shape.components() == 1) {
      out[0] = shape.scalar() == 'f' ? 0.5 : 0;
    } else if (type.has("U")) {
      out[2 < out.length ? 2 : out.length - 1] = 1;
    }
    return out;
  }

  private static String describe(double[] value, org.shadeweaver.emit.Std140.Shape shape) {
    if (shape.columns() > 1) return "the identity";
    StringBuilder out = new StringBuilder();
    for (int i = 0; i < value.length; i++) {
      double d = value[i];
      out.append(i == 0 ? "" : ",")
          .append(d == Math.rint(d) ? Long.toString((long) d) : Double.toString(d));
    }
    return out.toString();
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
        diagnostics.warning(
            DiagnosticCode.SCENE_UNUSED,
            u.position(),
            "no shader reads uniform '" + u.name() + "'");
      }
    }
    for (Scene.TextureSpec t : scene.textures().values()) {
      if (!used.contains(t.name())) {
        diagnostics.warning(
            DiagnosticCode.SCENE_UNUSED,
            t.position(),
            "no shader reads texture '" + t.name() + "'");
      }
    }
    if (scene.shadow() != null && !used.contains(scene.shadow().name())) {
      diagnostics.warning(
          DiagnosticCode.SCENE_UNUSED,
          scene.shadow().position(),
          "no shader reads shadow map '" + scene.shadow().name() + "'");
    }
    if (scene.light() != null && !lightUsed) {
      diagnostics.warning(
          DiagnosticCode.SCENE_UNUSED,
          scene.light().at(),
          "no shader reads the light (lightPos..., lightColor)");
    }
    if (scene.projector() != null && !projectorUsed) {
      diagnostics.warning(
          DiagnosticCode.SCENE_UNUSED,
          scene.projector().position(),
          "no shader reads the projector (matLight..., a shadow map)");
    }
  }

  void error(Position at, String message) {
    failed = true;
    diagnostics.error(DiagnosticCode.SCENE_TYPE_MISMATCH, at, message);
  }
}
