package org.shadeweaver.render;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.shadeweaver.source.Position;

/**
 * What a scene file describes: one mesh, its model transform, a camera, a point light, an optional
 * projector (the light's view for projective textures and shadow maps), uniform values, textures,
 * an optional shadow map, the background, the image size, and the transforms the scene declares
 * unitary (space-free shading; checked against the model and the camera by {@link SceneSpaces}).
 * Read by {@link SceneParser}; bound to woven shaders by {@link RenderInputs}.
 *
 * @param path the scene file as given, for diagnostics
 * @param directory the folder relative paths (PNG textures) are resolved against
 * @param light null when the scene has no {@code light} statement
 * @param projector null when the scene has no {@code projector} statement
 * @param shadow null when the scene has no {@code shadow} statement
 * @param background linear RGBA clear colour
 * @param unitary the codes of the {@code unitary} statement in file order, empty without one
 * @param mesh the {@code mesh} statement
 * @param model the object-to-world transform
 * @param camera the camera, {@link #DEFAULT_CAMERA} unless given
 * @param uniforms the {@code uniform} statements by name, in file order
 * @param textures the {@code texture} statements by name, in file order
 * @param width the image width
 * @param height the image height
 */
public record Scene(
    String path,
    Path directory,
    MeshSpec mesh,
    Transform model,
    View camera,
    Light light,
    View projector,
    Map<String, UniformValue> uniforms,
    Map<String, TextureSpec> textures,
    Shadow shadow,
    double[] background,
    int width,
    int height,
    List<Unitary> unitary) {
  /**
   * Copies the maps, the background and the unitary codes.
   *
   * @param path the scene file as given
   * @param directory the folder relative paths are resolved against
   * @param mesh the {@code mesh} statement
   * @param model the object-to-world transform
   * @param camera the camera
   * @param light the point light, or null
   * @param projector the projector, or null
   * @param uniforms the uniform statements by name
   * @param textures the texture statements by name
   * @param shadow the shadow statement, or null
   * @param background linear RGBA clear colour
   * @param width the image width
   * @param height the image height
   * @param unitary the unitary codes, in file order
   */
  public Scene {
    uniforms = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(uniforms));
    textures = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(textures));
    background = background.clone();
    unitary = List.copyOf(unitary);
  }

  /**
   * This scene rendered at another image size.
   *
   * @param newWidth the image width
   * @param newHeight the image height
   * @return the scene at that size
   */
  public Scene withSize(int newWidth, int newHeight) {
    return new Scene(
        path,
        directory,
        mesh,
        model,
        camera,
        light,
        projector,
        uniforms,
        textures,
        shadow,
        background,
        newWidth,
        newHeight,
        unitary);
  }

  /**
   * This scene seen from another camera (the live preview's orbit).
   *
   * @param newCamera the camera to use
   * @return a copy with that camera
   */
  public Scene withCamera(View newCamera) {
    return new Scene(
        path,
        directory,
        mesh,
        model,
        newCamera,
        light,
        projector,
        uniforms,
        textures,
        shadow,
        background,
        width,
        height,
        unitary);
  }

  /**
   * The transform codes the scene declares unitary, in file order.
   *
   * @return codes such as {@code O2W}
   */
  public java.util.Set<String> unitaryCodes() {
    java.util.Set<String> out = new java.util.LinkedHashSet<>();
    for (Unitary u : unitary) out.add(u.code());
    return out;
  }

  /**
   * One transform code of a {@code unitary O2W,W2E} statement ({@code X2Y}, X and Y among T, O, W,
   * E), where it was written: the application's promise that the transform is rigid.
   *
   * @param code the transform code, such as {@code O2W}
   * @param position where it is written, for diagnostics
   */
  public record Unitary(String code, Position position) {}

  /** The default camera: from {@code 0,0,3} toward the origin, 45 degrees, near 0.1, far 100. */
  public static final View DEFAULT_CAMERA =
      new View(new double[] {0, 0, 3}, new double[3], new double[] {0, 1, 0}, 45, 0.1, 100, null);

  /** Identity model transform. */
  public static final Transform IDENTITY =
      new Transform(new double[3], new double[3], new double[] {1, 1, 1}, null);

  /**
   * A {@code mesh} statement: the kind and its numeric parameters, defaults filled in.
   *
   * @param kind the mesh kind
   * @param parameters parameter name to value
   * @param position where the statement is
   */
  public record MeshSpec(MeshKind kind, Map<String, Double> parameters, Position position) {
    /**
     * Copies the parameters.
     *
     * @param kind the mesh kind
     * @param parameters parameter name to value
     * @param position where the statement is
     */
    public MeshSpec {
      parameters = Map.copyOf(parameters);
    }

    /**
     * {@return the value of a parameter, which the parser has filled in}
     *
     * @param key the parameter's name
     */
    public double get(String key) {
      Double v = parameters.get(key);
      if (v == null) throw new IllegalStateException("mesh parameter '" + key + "' has no value");
      return v;
    }
  }

  /**
   * Object to world: scale, then rotate about X, then Y, then Z (degrees), then translate.
   *
   * @param translate the move, world units
   * @param rotateDegrees the rotations about X, Y and Z, degrees
   * @param scale the scale factors along X, Y and Z
   * @param position where the statement is, or null for {@link #IDENTITY}
   */
  public record Transform(
      double[] translate, double[] rotateDegrees, double[] scale, Position position) {
    /** {@return the object-to-world matrix} */
    public Mat4 matrix() {
      return Mat4.translation(translate[0], translate[1], translate[2])
          .times(Mat4.rotationZ(rotateDegrees[2]))
          .times(Mat4.rotationY(rotateDegrees[1]))
          .times(Mat4.rotationX(rotateDegrees[0]))
          .times(Mat4.scaling(scale[0], scale[1], scale[2]));
    }
  }

  /**
   * A camera or projector: a look-at view and a perspective with a vertical field of view.
   *
   * @param eye the position, world space
   * @param target the point looked at
   * @param up the up direction
   * @param fovDegrees the vertical field of view
   * @param near the near plane's distance
   * @param far the far plane's distance
   * @param position where the statement is, or null for {@link #DEFAULT_CAMERA}
   */
  public record View(
      double[] eye,
      double[] target,
      double[] up,
      double fovDegrees,
      double near,
      double far,
      Position position) {
    /** {@return the world-to-eye matrix} */
    public Mat4 view() {
      return Mat4.lookAt(eye, target, up);
    }
  }

  /**
   * A point light in world space with a linear RGB colour.
   *
   * @param position the light's position, world space
   * @param color its linear RGB colour
   * @param at where the statement is
   */
  public record Light(double[] position, double[] color, Position at) {}

  /**
   * A {@code uniform NAME = v,...} statement.
   *
   * @param name the uniform's name
   * @param values its components
   * @param position where the statement is
   */
  public record UniformValue(String name, double[] values, Position position) {}

  /**
   * A {@code texture NAME = KIND ...} statement.
   *
   * @param argument the source texture of {@code normals-from}, the path of {@code png}, else null
   * @param parameters numeric parameters with defaults filled in (colours have three components)
   * @param name the texture's name, which a sampler of the same name reads
   * @param kind the texture kind
   * @param position where the statement is
   */
  public record TextureSpec(
      String name,
      TextureKind kind,
      String argument,
      Map<String, double[]> parameters,
      Position position) {
    /**
     * Copies the parameters.
     *
     * @param name the texture's name
     * @param kind the texture kind
     * @param argument the source texture or the path, else null
     * @param parameters numeric parameters
     * @param position where the statement is
     */
    public TextureSpec {
      parameters = Map.copyOf(parameters);
    }

    /**
     * {@return the first component of a parameter, which the parser has filled in}
     *
     * @param key the parameter's name
     */
    public double number(String key) {
      return vector(key)[0];
    }

    /**
     * {@return a copy of a parameter's components}
     *
     * @param key the parameter's name
     */
    public double[] vector(String key) {
      double[] v = parameters.get(key);
      if (v == null)
        throw new IllegalStateException("texture parameter '" + key + "' has no value");
      return v.clone();
    }

    /**
     * Whether a sampler of type {@code TEXCUBE} reads it, rather than {@code TEX2D}.
     *
     * @return whether it is a cube map
     */
    public boolean isCube() {
      return kind.isCube();
    }
  }

  /**
   * A {@code shadow NAME size=N} statement: sampler NAME reads the harness's shadow pre-pass.
   *
   * @param name the sampler the shadow map binds to
   * @param size the shadow map's side in texels
   * @param position where the statement is
   */
  public record Shadow(String name, int size, Position position) {}

  /**
   * All names a {@code uniform} or {@code texture} statement gives, in file order.
   *
   * @return the names
   */
  public List<String> givenNames() {
    List<String> out = new java.util.ArrayList<>(uniforms.keySet());
    out.addAll(textures.keySet());
    if (shadow != null) out.add(shadow.name());
    return out;
  }
}
