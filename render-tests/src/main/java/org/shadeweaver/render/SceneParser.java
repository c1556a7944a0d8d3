package org.shadeweaver.render;

import static org.shadeweaver.render.SceneParameter.count;
import static org.shadeweaver.render.SceneParameter.positive;
import static org.shadeweaver.render.SceneParameter.schema;
import static org.shadeweaver.render.SceneParameter.vector;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.SourceFile;

/**
 * Reads a scene file. One statement a line; {@code #} starts a comment; parameters are {@code
 * key=value}, a value one number or a comma-separated vector ({@code 0,0.6,3.2}), in any order,
 * each at most once, defaults as listed. Numbers are decimal, angles in degrees, colours linear
 * RGB.
 *
 * <pre>
 * mesh sphere radius=1 segments=64 rings=32
 * mesh torus major=1 minor=0.35 segments=64 rings=32
 * mesh plane size=2 segments=1          # in XZ, facing +Y
 * mesh cube size=1                      # per-face normals and texture coordinates
 * mesh teapot subdivisions=8 scale=1    # Newell's 32 patches, +Y up, standing on y = 0
 * model translate=0,0,0 rotate=0,0,0 scale=1        # scale: one number or three
 * camera eye=0,0,3 target=0,0,0 up=0,1,0 fov=45 near=0.1 far=100
 * light position=2,3,2.5 color=1,1,1
 * projector eye=.. target=0,0,0 up=0,1,0 fov=45 near=0.1 far=100
 * uniform NAME = 0.66                   # 1 to 16 numbers, as many as the uniform's GLSL type holds
 * texture NAME = bumps size=256 count=40 seed=1 radius=0.08
 * texture NAME = normals-from SOURCE strength=4      # SOURCE: a texture defined above
 * texture NAME = checker size=256 squares=8 a=1,1,1 b=0.2,0.2,0.2
 * texture NAME = sky size=128           # a cube map
 * texture NAME = png PATH srgb=1        # PATH relative to the scene file, quoted if it has blanks
 * shadow NAME size=1024                 # sampler NAME reads the harness's shadow pre-pass
 * background 0.1,0.1,0.12               # RGB or RGBA, alpha 1 when left out
 * image width=256 height=256
 * unitary O2W,W2E                       # transforms the application keeps rigid (space-free)
 * </pre>
 *
 * <p>The {@code mesh} and {@code texture} lines are the {@link MeshKind} and {@link TextureKind}
 * tables the parser reads and the meshes and textures are built from ({@code synopsis()}); a test
 * keeps this listing and the README in step.
 *
 * <p>{@code unitary} lists transform codes {@code X2Y} (X and Y two of T, O, W, E; each with its
 * inverse), commas between them: what the render's weave may assume rigid (space inference: with
 * {@code O2W,W2E} a space-free Lambert runs in object space; without, in eye space). The scene must
 * make them true ({@link SceneSpaces}): a declared {@code O2W} with a {@code model} that scales or
 * shears, or a {@code T2O} whose mesh has a frame that is not orthonormal, is an error at the code.
 * {@code weaver render --unitary} replaces the statement.
 *
 * <p>Exactly one {@code mesh} is required; {@code model}, {@code camera}, {@code light}, {@code
 * projector}, {@code background}, {@code image}, {@code unitary} and {@code shadow} may appear
 * once; a {@code uniform} or {@code texture} name once. Without {@code camera} the camera is {@link
 * Scene#DEFAULT_CAMERA}; without {@code model} the identity. Every problem is reported with its
 * line and column (codes S001 on); the parser never throws on bad input and returns null when it
 * reported an error.
 */
public final class SceneParser {
  private static final Map<String, SceneParameter> MODEL =
      schema(
          vector("translate", 0, 0, 0),
          vector("rotate", 0, 0, 0),
          new SceneParameter(
              "scale", new int[] {1, 3}, new double[] {1}, Double.NEGATIVE_INFINITY, false));
  private static final Map<String, SceneParameter> VIEW =
      schema(
          vector("eye", 0, 0, 3),
          vector("target", 0, 0, 0),
          vector("up", 0, 1, 0),
          positive("fov", 45),
          positive("near", 0.1),
          positive("far", 100));
  private static final Map<String, SceneParameter> LIGHT =
      schema(vector("position", 2, 3, 2.5), vector("color", 1, 1, 1));
  private static final Map<String, SceneParameter> SHADOW = schema(count("size", 1024, 1));
  private static final Map<String, SceneParameter> IMAGE =
      schema(count("width", 256, 1), count("height", 256, 1));

  private final Diagnostics diagnostics;
  private SourceFile file;
  private boolean failed;

  /**
   * A parser that reports every problem of a scene file to {@code diagnostics}.
   *
   * @param diagnostics where problems are reported
   */
  public SceneParser(Diagnostics diagnostics) {
    this.diagnostics = diagnostics;
  }

  /**
   * Reads and parses a scene file; relative paths resolve against its folder. Null on any error.
   *
   * @param path the scene file
   * @return the scene, or null
   */
  public Scene read(Path path) {
    SourceFile source = SourceFile.read(path, diagnostics);
    if (source == null) return null;
    Path parent = path.toAbsolutePath().getParent();
    return parse(source, parent == null ? Path.of(".") : parent);
  }

  /**
   * Parses {@code file}; relative paths resolve against {@code directory}. Null on any error.
   *
   * @param file the scene file's text
   * @param directory the folder relative paths resolve against
   * @return the scene, or null
   */
  public Scene parse(SourceFile file, Path directory) {
    this.file = file;
    this.failed = false;
    diagnostics.register(file);
    Builder b = new Builder();
    List<String> lines = file.lines();
    for (int i = 0; i < lines.size(); i++) {
      List<Token> tokens = tokenize(lines.get(i), i + 1);
      if (tokens == null || tokens.isEmpty()) continue;
      statement(tokens, b);
    }
    if (b.mesh == null && !failed) {
      error(
          DiagnosticCode.SCENE_NO_MESH,
          new Position(file.path(), 1, 1),
          "scene has no 'mesh' statement");
    }
    if (b.mesh == null) return null;
    Scene scene =
        new Scene(
            file.path(),
            directory,
            b.mesh,
            b.model == null ? Scene.IDENTITY : b.model,
            b.camera == null ? Scene.DEFAULT_CAMERA : b.camera,
            b.light,
            b.projector,
            b.uniforms,
            b.textures,
            b.shadow,
            b.background == null ? new double[] {0, 0, 0, 1} : b.background,
            b.width,
            b.height,
            b.unitary);
    // Checked even after another error, so every broken promise is reported at once.
    for (Scene.Unitary u : scene.unitary()) {
      SceneSpaces.Problem p = SceneSpaces.problem(scene, u.code());
      if (p != null) error(DiagnosticCode.SCENE_BAD_VALUE, u.position(), p.message());
    }
    return failed ? null : scene;
  }

  /** One statement: {@code uniform} and {@code texture} once per name, the others once. */
  private void statement(List<Token> t, Builder b) {
    Token head = t.get(0);
    switch (head.text) {
      case "mesh" -> {
        if (!repeated(b, head)) mesh(t, b);
      }
      case "model" -> {
        if (!repeated(b, head)) model(t, b);
      }
      case "camera" -> {
        if (!repeated(b, head)) b.camera = view(t);
      }
      case "projector" -> {
        if (!repeated(b, head)) b.projector = view(t);
      }
      case "light" -> {
        if (!repeated(b, head)) light(t, b);
      }
      case "uniform" -> uniform(t, b);
      case "texture" -> texture(t, b);
      case "shadow" -> {
        if (!repeated(b, head)) shadow(t, b);
      }
      case "background" -> {
        if (!repeated(b, head)) background(t, b);
      }
      case "image" -> {
        if (!repeated(b, head)) image(t, b);
      }
      case "unitary" -> {
        if (!repeated(b, head)) unitary(t, b);
      }
      default ->
          error(
              DiagnosticCode.SCENE_UNKNOWN_STATEMENT,
              pos(head),
              "unknown statement '"
                  + head.text
                  + "' (expected mesh, model, camera, light, projector, uniform, texture,"
                  + " shadow, background, image or unitary)");
    }
  }

  /** {@code mesh KIND key=value...}, as {@link MeshKind} says. */
  private void mesh(List<Token> t, Builder b) {
    Token head = t.get(0);
    if (t.size() < 2) {
      error(
          DiagnosticCode.SCENE_SYNTAX,
          end(head),
          "expected a mesh kind after 'mesh' (" + String.join(", ", MeshKind.keywords()) + ")");
      return;
    }
    Token kind = t.get(1);
    MeshKind mesh = MeshKind.named(kind.text);
    if (mesh == null) {
      error(
          DiagnosticCode.SCENE_UNKNOWN_KIND,
          pos(kind),
          "unknown mesh kind '"
              + kind.text
              + "' (expected "
              + String.join(", ", MeshKind.keywords())
              + ")");
      return;
    }
    Map<String, double[]> p = parameters(t, 2, mesh.parameters(), "mesh " + kind.text);
    if (p == null) return;
    Map<String, Double> flat = new HashMap<>();
    p.forEach((k, v) -> flat.put(k, v[0]));
    b.mesh = new Scene.MeshSpec(mesh, flat, pos(head));
  }

  /** {@code model translate= rotate= scale=}; a scale of one number scales uniformly. */
  private void model(List<Token> t, Builder b) {
    Position at = pos(t.get(0));
    Map<String, double[]> p = parameters(t, 1, MODEL, "model");
    if (p == null) return;
    double[] s = p.get("scale");
    if (s.length == 1) s = new double[] {s[0], s[0], s[0]};
    for (double c : s) {
      if (c == 0) {
        error(DiagnosticCode.SCENE_BAD_VALUE, at, "'scale' must not be zero");
        return;
      }
    }
    b.model = new Scene.Transform(p.get("translate"), p.get("rotate"), s, at);
  }

  /** {@code camera ...} or {@code projector ...}; null after an error. */
  private Scene.View view(List<Token> t) {
    Token head = t.get(0);
    Map<String, double[]> p = parameters(t, 1, VIEW, head.text);
    return p == null ? null : view(p, pos(head), head.text);
  }

  private void light(List<Token> t, Builder b) {
    Map<String, double[]> p = parameters(t, 1, LIGHT, "light");
    if (p != null) b.light = new Scene.Light(p.get("position"), p.get("color"), pos(t.get(0)));
  }

  /** {@code shadow NAME size=N}. */
  private void shadow(List<Token> t, Builder b) {
    Token name = named(t, "shadow");
    if (name == null || taken(b, name)) return;
    Map<String, double[]> p = parameters(t, 2, SHADOW, "shadow");
    if (p != null) b.shadow = new Scene.Shadow(name.text, (int) p.get("size")[0], pos(name));
  }

  /** {@code background r,g,b} or {@code r,g,b,a}. */
  private void background(List<Token> t, Builder b) {
    if (t.size() != 2) {
      error(
          DiagnosticCode.SCENE_SYNTAX,
          t.size() < 2 ? end(t.get(0)) : pos(t.get(2)),
          "expected one colour after 'background', such as 0.1,0.1,0.12");
      return;
    }
    double[] c = numbers(t.get(1));
    if (c == null) return;
    if (c.length != 3 && c.length != 4) {
      error(
          DiagnosticCode.SCENE_BAD_VALUE,
          pos(t.get(1)),
          "a background has 3 or 4 components," + " not " + c.length);
      return;
    }
    b.background = c.length == 4 ? c : new double[] {c[0], c[1], c[2], 1};
  }

  private void image(List<Token> t, Builder b) {
    Map<String, double[]> p = parameters(t, 1, IMAGE, "image");
    if (p == null) return;
    b.width = (int) p.get("width")[0];
    b.height = (int) p.get("height")[0];
  }

  /**
   * {@code unitary O2W,W2E}: transform codes, commas or blanks between them; each once, counting a
   * code and its inverse as one.
   */
  private void unitary(List<Token> t, Builder b) {
    if (t.size() < 2) {
      error(
          DiagnosticCode.SCENE_SYNTAX,
          end(t.get(0)),
          "expected transform codes after" + " 'unitary', such as O2W,W2E");
      return;
    }
    Map<String, Position> seen = new HashMap<>();
    List<Scene.Unitary> out = new ArrayList<>();
    for (int i = 1; i < t.size(); i++) {
      Token token = t.get(i);
      int column = token.column;
      String[] parts = token.text.split(",", -1);
      for (int k = 0; k < parts.length; k++) {
        String code = parts[k];
        Position at = new Position(file.path(), token.line, column);
        column += code.length() + 1;
        if (code.isEmpty()) {
          // "O2W, W2E": the comma may end a word when another word follows.
          if (k == parts.length - 1 && k > 0 && i < t.size() - 1) continue;
          error(DiagnosticCode.SCENE_SYNTAX, at, "missing transform code in '" + token.text + "'");
          continue;
        }
        if (token.quoted || !org.shadeweaver.space.SpaceModel.isTransform(code)) {
          error(DiagnosticCode.SCENE_BAD_VALUE, at, SceneSpaces.notATransform(code));
          continue;
        }
        String inverse = code.charAt(2) + "2" + code.charAt(0);
        Position first = seen.containsKey(code) ? seen.get(code) : seen.get(inverse);
        if (first != null) {
          error(
              DiagnosticCode.SCENE_DUPLICATE,
              at,
              "'"
                  + code
                  + "' is already declared at column "
                  + first.column()
                  + " (a transform is unitary with its inverse)");
          continue;
        }
        seen.put(code, at);
        out.add(new Scene.Unitary(code, at));
      }
    }
    b.unitary = out;
  }

  private Scene.View view(Map<String, double[]> p, Position at, String what) {
    double[] eye = p.get("eye");
    double[] target = p.get("target");
    double[] up = p.get("up");
    double fov = p.get("fov")[0];
    double near = p.get("near")[0];
    double far = p.get("far")[0];
    double[] dir = Vectors.sub(target, eye);
    if (Vectors.length(dir) < 1e-9) {
      error(
          DiagnosticCode.SCENE_BAD_VALUE,
          at,
          "the " + what + "'s eye and target are the same point");
      return null;
    }
    if (Vectors.length(up) < 1e-9
        || Vectors.length(Vectors.cross(dir, up))
            < 1e-9 * Vectors.length(dir) * Vectors.length(up)) {
      error(
          DiagnosticCode.SCENE_BAD_VALUE,
          at,
          "the " + what + "'s 'up' is zero or parallel to its view direction");
      return null;
    }
    if (fov >= 180) {
      error(DiagnosticCode.SCENE_BAD_VALUE, at, "'fov' must be below 180 degrees, not " + fmt(fov));
      return null;
    }
    if (far <= near) {
      error(
          DiagnosticCode.SCENE_BAD_VALUE,
          at,
          "'far' (" + fmt(far) + ") must exceed 'near' (" + fmt(near) + ")");
      return null;
    }
    return new Scene.View(eye, target, up, fov, near, far, at);
  }

  /** {@code uniform NAME = v,...}: one number or one comma-separated vector. */
  private void uniform(List<Token> t, Builder b) {
    Token name = named(t, "uniform");
    if (name == null || taken(b, name)) return;
    if (t.size() == 3) {
      error(DiagnosticCode.SCENE_SYNTAX, end(t.get(2)), "expected a value after '='");
      return;
    }
    if (t.size() > 4) {
      error(
          DiagnosticCode.SCENE_SYNTAX,
          pos(t.get(4)),
          "unexpected '"
              + t.get(4).text
              + "' after the value (write vectors with commas: 1,0.5,0)");
      return;
    }
    double[] v = numbers(t.get(3));
    if (v == null) return;
    if (v.length > 16) {
      error(
          DiagnosticCode.SCENE_BAD_VALUE,
          pos(t.get(3)),
          "a uniform has at most 16 components, not " + v.length);
      return;
    }
    b.uniforms.put(name.text, new Scene.UniformValue(name.text, v, pos(name)));
  }

  /** {@code texture NAME = KIND [SOURCE or PATH] key=value...}, as {@link TextureKind} says. */
  private void texture(List<Token> t, Builder b) {
    Token name = named(t, "texture");
    if (name == null || taken(b, name)) return;
    if (t.size() == 3) {
      error(
          DiagnosticCode.SCENE_SYNTAX,
          end(t.get(2)),
          "expected a texture kind after '=' (" + String.join(", ", TextureKind.keywords()) + ")");
      return;
    }
    Token kindToken = t.get(3);
    TextureKind kind = kindToken.quoted ? null : TextureKind.named(kindToken.text);
    if (kind == null) {
      error(
          DiagnosticCode.SCENE_UNKNOWN_KIND,
          pos(kindToken),
          "unknown texture kind '"
              + kindToken.text
              + "' (expected "
              + String.join(", ", TextureKind.keywords())
              + ")");
      return;
    }
    Token argument = null;
    if (kind.argument() != TextureKind.Argument.NONE) {
      argument = textureArgument(t, kind, b);
      if (argument == null) return;
    }
    Map<String, double[]> p =
        parameters(t, argument == null ? 4 : 5, kind.parameters(), "texture " + kind.keyword());
    if (p == null) return;
    b.textures.put(
        name.text,
        new Scene.TextureSpec(
            name.text, kind, argument == null ? null : argument.text, p, pos(name)));
  }

  /** The word after a texture kind that takes one: a source texture or a path; null on error. */
  private Token textureArgument(List<Token> t, TextureKind kind, Builder b) {
    if (t.size() <= 4 || t.get(4).text.equals("=") || (t.size() > 5 && t.get(5).text.equals("="))) {
      error(
          DiagnosticCode.SCENE_SYNTAX,
          t.size() <= 4 ? end(t.get(3)) : pos(t.get(4)),
          "expected " + kind.argument().description() + " after '" + kind.keyword() + "'");
      return null;
    }
    Token arg = t.get(4);
    if (kind.argument() != TextureKind.Argument.TEXTURE) return arg;
    Scene.TextureSpec source = b.textures.get(arg.text);
    if (source == null) {
      error(
          DiagnosticCode.SCENE_UNKNOWN_TEXTURE,
          pos(arg),
          "no texture '" + arg.text + "' is defined above this line");
      return null;
    }
    if (source.isCube()) {
      error(
          DiagnosticCode.SCENE_TYPE_MISMATCH,
          pos(arg),
          "'"
              + kind.keyword()
              + "' needs a 2D"
              + " height texture; '"
              + arg.text
              + "' is a cube map");
      return null;
    }
    return arg;
  }

  /** Checks {@code KEYWORD NAME =} and returns the name token. */
  private Token named(List<Token> t, String keyword) {
    if (t.size() < 2 || t.get(1).text.equals("=")) {
      error(
          DiagnosticCode.SCENE_SYNTAX,
          t.size() < 2 ? end(t.get(0)) : pos(t.get(1)),
          "expected a name after '" + keyword + "'");
      return null;
    }
    Token name = t.get(1);
    if (!name.text.matches("[A-Za-z_][A-Za-z0-9_]*") || name.quoted) {
      error(DiagnosticCode.SCENE_SYNTAX, pos(name), "'" + name.text + "' is not a GLSL identifier");
      return null;
    }
    if (keyword.equals("shadow")) return name;
    if (t.size() < 3 || !t.get(2).text.equals("=")) {
      error(
          DiagnosticCode.SCENE_SYNTAX,
          t.size() < 3 ? end(name) : pos(t.get(2)),
          "expected '=' after '" + name.text + "'");
      return null;
    }
    return name;
  }

  private boolean taken(Builder b, Token name) {
    Position first = b.names.putIfAbsent(name.text, pos(name));
    if (first == null) return false;
    error(
        DiagnosticCode.SCENE_DUPLICATE,
        pos(name),
        "'" + name.text + "' is already given at line " + first.line());
    return true;
  }

  /** Whether a once-only statement appeared before (reported); else records it. */
  private boolean repeated(Builder b, Token head) {
    Position first = b.seen.putIfAbsent(head.text, pos(head));
    if (first == null) return false;
    error(
        DiagnosticCode.SCENE_DUPLICATE,
        pos(head),
        "a scene has one '" + head.text + "' statement; the first is at line " + first.line());
    return true;
  }

  /** Parses {@code key=value} triples from index {@code from}; fills defaults; null on error. */
  private Map<String, double[]> parameters(
      List<Token> t, int from, Map<String, SceneParameter> schema, String what) {
    Map<String, double[]> out = new HashMap<>();
    Map<String, Token> given = new HashMap<>();
    boolean ok = true;
    int i = from;
    while (i < t.size()) {
      Token key = t.get(i);
      if (key.text.equals("=") || i + 1 >= t.size() || !t.get(i + 1).text.equals("=")) {
        error(
            DiagnosticCode.SCENE_SYNTAX, pos(key), "expected key=value, found '" + key.text + "'");
        return null;
      }
      if (i + 2 >= t.size() || t.get(i + 2).text.equals("=")) {
        error(
            DiagnosticCode.SCENE_SYNTAX,
            end(t.get(i + 1)),
            "expected a value after '" + key.text + "='");
        return null;
      }
      Token value = t.get(i + 2);
      i += 3;
      SceneParameter p = schema.get(key.text);
      if (p == null) {
        error(
            DiagnosticCode.SCENE_UNKNOWN_PARAMETER,
            pos(key),
            "'"
                + what
                + "' has no parameter '"
                + key.text
                + "'"
                + (schema.isEmpty()
                    ? ""
                    : " (expected " + String.join(", ", schema.keySet()) + ")"));
        ok = false;
        continue;
      }
      if (given.put(key.text, key) != null) {
        error(DiagnosticCode.SCENE_DUPLICATE, pos(key), "'" + key.text + "' is given twice");
        ok = false;
        continue;
      }
      double[] v = numbers(value);
      String problem = v == null ? null : p.problem(v, value.text);
      if (problem != null) error(DiagnosticCode.SCENE_BAD_VALUE, pos(value), problem);
      if (v == null || problem != null) {
        ok = false;
        continue;
      }
      out.put(key.text, v);
    }
    if (!ok) return null;
    for (SceneParameter p : schema.values()) out.putIfAbsent(p.name(), p.fallback().clone());
    return out;
  }

  /** A comma-separated list of finite decimal numbers; reports and returns null otherwise. */
  private double[] numbers(Token token) {
    String[] parts = token.text.split(",", -1);
    double[] out = new double[parts.length];
    int column = token.column;
    for (int k = 0; k < parts.length; k++) {
      String s = parts[k];
      boolean good = !token.quoted && s.matches("[+-]?(\\d+\\.?\\d*|\\.\\d+)([eE][+-]?\\d+)?");
      double d = good ? Double.parseDouble(s) : Double.NaN;
      if (!good || !Double.isFinite(d)) {
        error(
            DiagnosticCode.SCENE_BAD_VALUE,
            new Position(file.path(), token.line, column),
            s.isEmpty() ? "missing number in '" + token.text + "'" : "'" + s + "' is not a number");
        return null;
      }
      out[k] = d;
      column += s.length() + 1;
    }
    return out;
  }

  private void error(DiagnosticCode code, Position at, String message) {
    failed = true;
    diagnostics.error(code, at, message);
  }

  private static String fmt(double d) {
    return SceneParameter.format(d);
  }

  private Position pos(Token t) {
    return new Position(file.path(), t.line, t.column);
  }

  private Position end(Token t) {
    return new Position(file.path(), t.line, t.column + t.text.length() + (t.quoted ? 2 : 0));
  }

  /** One word, {@code =}, or quoted string of a line, with its 1-based column. */
  private record Token(String text, int line, int column, boolean quoted) {}

  private List<Token> tokenize(String line, int number) {
    List<Token> out = new ArrayList<>();
    int i = 0;
    while (i < line.length()) {
      char c = line.charAt(i);
      if (c == '#') break;
      if (Character.isWhitespace(c)) {
        i++;
      } else if (c == '=') {
        out.add(new Token("=", number, i + 1, false));
        i++;
      } else if (c == '"') {
        int close = line.indexOf('"', i + 1);
        if (close < 0) {
          error(
              DiagnosticCode.SCENE_SYNTAX,
              new Position(file.path(), number, i + 1),
              "unterminated string");
          return null;
        }
        out.add(new Token(line.substring(i + 1, close), number, i + 1, true));
        i = close + 1;
      } else {
        int start = i;
        while (i < line.length()
            && !Character.isWhitespace(line.charAt(i))
            && "=#\"".indexOf(line.charAt(i)) < 0) {
          i++;
        }
        out.add(new Token(line.substring(start, i), number, start + 1, false));
      }
    }
    return out;
  }

  private static final class Builder {
    final Map<String, Position> seen = new HashMap<>();
    final Map<String, Position> names = new HashMap<>();
    final Map<String, Scene.UniformValue> uniforms = new LinkedHashMap<>();
    final Map<String, Scene.TextureSpec> textures = new LinkedHashMap<>();
    Scene.MeshSpec mesh;
    Scene.Transform model;
    Scene.View camera;
    Scene.View projector;
    Scene.Light light;
    Scene.Shadow shadow;
    double[] background;
    int width = 256;
    int height = 256;
    List<Scene.Unitary> unitary = List.of();
  }
}
