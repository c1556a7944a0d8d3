package org.shadeweaver.render;

import static org.shadeweaver.render.SceneParameter.count;
import static org.shadeweaver.render.SceneParameter.number;
import static org.shadeweaver.render.SceneParameter.positive;
import static org.shadeweaver.render.SceneParameter.vector;
import static org.shadeweaver.render.SceneParameter.whole;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.shadeweaver.source.Diagnostics;

/**
 * The kinds of a scene's {@code texture NAME = KIND ...} statement, one row each: the keyword, the
 * word that follows it (none, a source texture or a file path), whether it makes a cube map, the
 * parameters it accepts (defaults and ranges) and the generator that makes it ({@link
 * TextureGenerator} describes each). {@link SceneParser} reads against this table, {@link
 * TextureGenerator#make} builds from it, and the listing in {@link SceneParser}'s Javadoc is
 * checked against {@link #synopsis()}.
 */
public enum TextureKind {
  /**
   * Raised-cosine bumps of random centre and radius in a height field ({@code size}, {@code count},
   * {@code seed}, {@code radius}).
   */
  BUMPS(
      "bumps",
      Argument.NONE,
      false,
      (spec, built, directory, diagnostics) ->
          TextureGenerator.bumps(
              (int) spec.number("size"),
              (int) spec.number("count"),
              (long) spec.number("seed"),
              spec.number("radius")),
      count("size", 256, 1),
      count("count", 40, 0),
      whole("seed", 1),
      positive("radius", 0.08)),
  /** Tangent-space normals from an earlier height-field texture ({@code strength}). */
  NORMALS_FROM(
      "normals-from",
      Argument.TEXTURE,
      false,
      (spec, built, directory, diagnostics) ->
          TextureGenerator.normalsFrom(built.get(spec.argument()), spec.number("strength")),
      number("strength", 4)),
  /** A checkerboard of two colours ({@code size}, {@code squares}, {@code a}, {@code b}). */
  CHECKER(
      "checker",
      Argument.NONE,
      false,
      (spec, built, directory, diagnostics) ->
          TextureGenerator.checker(
              (int) spec.number("size"),
              (int) spec.number("squares"),
              spec.vector("a"),
              spec.vector("b")),
      count("size", 256, 1),
      count("squares", 8, 1),
      vector("a", 1, 1, 1),
      vector("b", 0.2, 0.2, 0.2)),
  /** A cube map of an outdoor sky over a checkered ground ({@code size}). */
  SKY(
      "sky",
      Argument.NONE,
      true,
      (spec, built, directory, diagnostics) -> TextureGenerator.sky((int) spec.number("size")),
      count("size", 128, 1)),
  /** An image file, decoded from sRGB unless {@code srgb=0}. */
  PNG(
      "png",
      Argument.FILE,
      false,
      (spec, built, directory, diagnostics) -> TextureGenerator.png(spec, directory, diagnostics),
      count("srgb", 1, 0));

  /** The word after the keyword, if any, with its placeholder in the reference. */
  public enum Argument {
    /** No argument. */
    NONE(null, null),
    /** A texture defined on an earlier line (the height field of {@code normals-from}). */
    TEXTURE("SOURCE", "a texture name"),
    /** A file relative to the scene file, quoted if it has blanks. */
    FILE("PATH", "a file path");

    private final String placeholder;
    private final String description;

    Argument(String placeholder, String description) {
      this.placeholder = placeholder;
      this.description = description;
    }

    /**
     * {@return the argument's placeholder in the reference, such as {@code PATH}, or null for none}
     */
    public String placeholder() {
      return placeholder;
    }

    /**
     * What a message says is missing: {@code a file path}.
     *
     * @return the description
     */
    public String description() {
      return description;
    }
  }

  /** Makes the texture of a statement; null after reporting a problem (an unreadable file). */
  @FunctionalInterface
  interface Generator {
    Texture make(
        Scene.TextureSpec spec,
        Map<String, Texture> built,
        Path directory,
        Diagnostics diagnostics);
  }

  private final String keyword;
  private final Argument argument;
  private final boolean cube;
  private final Generator generator;
  private final Map<String, SceneParameter> parameters;

  TextureKind(
      String keyword,
      Argument argument,
      boolean cube,
      Generator generator,
      SceneParameter... parameters) {
    this.keyword = keyword;
    this.argument = argument;
    this.cube = cube;
    this.generator = generator;
    this.parameters = SceneParameter.schema(parameters);
  }

  /**
   * The word after {@code =} in a scene file.
   *
   * @return the keyword
   */
  public String keyword() {
    return keyword;
  }

  /** {@return the word the kind takes after its keyword, if any} */
  public Argument argument() {
    return argument;
  }

  /**
   * Whether a sampler of type {@code TEXCUBE} reads it, rather than {@code TEX2D}.
   *
   * @return whether it is a cube map
   */
  public boolean isCube() {
    return cube;
  }

  Map<String, SceneParameter> parameters() {
    return parameters;
  }

  /**
   * The texture of {@code spec}; {@code built} holds the textures made so far by name (the source
   * of {@code normals-from}). Null after reporting a problem.
   */
  Texture make(
      Scene.TextureSpec spec, Map<String, Texture> built, Path directory, Diagnostics diagnostics) {
    return generator.make(spec, built, directory, diagnostics);
  }

  /**
   * The keyword and its argument placeholder: {@code png PATH}.
   *
   * @return the usage
   */
  public String usage() {
    return argument == Argument.NONE ? keyword : keyword + " " + argument.placeholder();
  }

  /**
   * The statement with every parameter at its default: {@code texture NAME = sky size=128}.
   *
   * @return the synopsis
   */
  public String synopsis() {
    StringBuilder out = new StringBuilder("texture NAME = ").append(usage());
    for (SceneParameter p : parameters.values()) out.append(' ').append(p.synopsis());
    return out.toString();
  }

  /**
   * The kind a scene file names {@code keyword}, or null.
   *
   * @param keyword a texture kind's keyword
   * @return the kind, or null
   */
  public static TextureKind named(String keyword) {
    for (TextureKind k : values()) if (k.keyword.equals(keyword)) return k;
    return null;
  }

  /**
   * Every keyword, in table order, for messages and documentation.
   *
   * @return the keywords
   */
  public static List<String> keywords() {
    List<String> out = new ArrayList<>();
    for (TextureKind k : values()) out.add(k.keyword);
    return out;
  }
}
