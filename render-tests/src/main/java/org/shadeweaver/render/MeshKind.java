package org.shadeweaver.render;

import static org.shadeweaver.render.SceneParameter.count;
import static org.shadeweaver.render.SceneParameter.positive;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.function.Function;

/**
 * The kinds of a scene's {@code mesh} statement, one row each: the keyword, the parameters it
 * accepts (defaults and ranges) and the builder that makes it. {@link SceneParser} reads against
 * this table, {@link MeshBuilder#of} builds from it, and the listing in {@link SceneParser}'s
 * Javadoc is checked against {@link #synopsis()}.
 */
public enum MeshKind {
  /** A UV sphere ({@code radius}, {@code segments}, {@code rings}). */
  SPHERE(
      "sphere",
      spec ->
          MeshBuilder.sphere(
              spec.get("radius"), (int) spec.get("segments"), (int) spec.get("rings")),
      positive("radius", 1),
      count("segments", 64, 3),
      count("rings", 32, 2)),
  /** A torus about the Y axis ({@code major}, {@code minor}, {@code segments}, {@code rings}). */
  TORUS(
      "torus",
      spec ->
          MeshBuilder.torus(
              spec.get("major"),
              spec.get("minor"),
              (int) spec.get("segments"),
              (int) spec.get("rings")),
      positive("major", 1),
      positive("minor", 0.35),
      count("segments", 64, 3),
      count("rings", 32, 3)),
  /** A square in the XZ plane facing +Y ({@code size}, {@code segments}). */
  PLANE(
      "plane",
      spec -> MeshBuilder.plane(spec.get("size"), (int) spec.get("segments")),
      positive("size", 2),
      count("segments", 1, 1)),
  /** A cube, four vertices a face ({@code size}). */
  CUBE("cube", spec -> MeshBuilder.cube(spec.get("size")), positive("size", 1)),
  /** The Utah teapot's Bezier patches, subdivided ({@code subdivisions}, {@code scale}). */
  TEAPOT(
      "teapot",
      spec -> Teapot.mesh((int) spec.get("subdivisions"), spec.get("scale")),
      count("subdivisions", 8, 1),
      positive("scale", 1));

  private final String keyword;
  private final Function<Scene.MeshSpec, Mesh> builder;
  private final Map<String, SceneParameter> parameters;

  MeshKind(String keyword, Function<Scene.MeshSpec, Mesh> builder, SceneParameter... parameters) {
    this.keyword = keyword;
    this.builder = builder;
    this.parameters = SceneParameter.schema(parameters);
  }

  /**
   * The word after {@code mesh} in a scene file.
   *
   * @return the keyword
   */
  public String keyword() {
    return keyword;
  }

  Map<String, SceneParameter> parameters() {
    return parameters;
  }

  /** The mesh of a statement of this kind (its parameters have their defaults filled in). */
  Mesh build(Scene.MeshSpec spec) {
    return builder.apply(spec);
  }

  /**
   * The statement with every parameter at its default: {@code mesh cube size=1}.
   *
   * @return the synopsis
   */
  public String synopsis() {
    StringBuilder out = new StringBuilder("mesh ").append(keyword);
    for (SceneParameter p : parameters.values()) out.append(' ').append(p.synopsis());
    return out.toString();
  }

  /**
   * The kind a scene file names {@code keyword}, or null.
   *
   * @param keyword a mesh kind's keyword
   * @return the kind, or null
   */
  public static MeshKind named(String keyword) {
    for (MeshKind k : values()) if (k.keyword.equals(keyword)) return k;
    return null;
  }

  /**
   * Every keyword, in table order, for messages and documentation.
   *
   * @return the keywords
   */
  public static List<String> keywords() {
    List<String> out = new ArrayList<>();
    for (MeshKind k : values()) out.add(k.keyword);
    return out;
  }
}
