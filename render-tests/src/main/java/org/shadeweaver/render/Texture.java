package org.shadeweaver.render;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * A float RGBA texture in the harness's texture layout ({@link HarnessInterface#TEXTURE}): {@code
 * layers} images (1 for 2D, 6 for a cube map in the order +X, -X, +Y, -Y, +Z, -Z), each {@code
 * height} rows of {@code width} texels. Row 0 is sampled at {@code v = 0} (2D) or {@code t = 0}
 * (cube face, Vulkan's face coordinates, see {@link CubeFaces}). 2D pictures keep OpenGL's
 * convention, v up: row 0 is the bottom row of a picture, so PNG files are stored bottom row first.
 *
 * @param width texels a row
 * @param height rows a layer
 * @param layers 1 for a 2D texture, 6 for a cube map
 * @param rgba the texels, linear RGBA floats, layer by layer, row by row
 */
public record Texture(int width, int height, int layers, float[] rgba) {
  /**
   * Checks the size and the layer count against the texel array.
   *
   * @param width texels a row
   * @param height rows a layer
   * @param layers 1 for a 2D texture, 6 for a cube map
   * @param rgba the texels, linear RGBA floats, layer by layer, row by row
   */
  public Texture {
    if (width < 1
        || height < 1
        || (layers != HarnessInterface.TEXTURE_LAYERS_2D
            && layers != HarnessInterface.TEXTURE_LAYERS_CUBE)) {
      throw new IllegalArgumentException("bad texture size");
    }
    if (layers == HarnessInterface.TEXTURE_LAYERS_CUBE && width != height) {
      throw new IllegalArgumentException("non-square cube face");
    }
    if (rgba.length != width * height * layers * 4) {
      throw new IllegalArgumentException("texel array does not match the size");
    }
  }

  /**
   * {@return a texture of that size, every texel transparent black}
   *
   * @param width texels a row
   * @param height rows a layer
   * @param layers 1 for a 2D texture, 6 for a cube map
   */
  public static Texture blank(int width, int height, int layers) {
    return new Texture(width, height, layers, new float[width * height * layers * 4]);
  }

  /**
   * A 1x1 texture (6 faces when {@code cube}) of one colour.
   *
   * @param cube whether to make a cube map
   * @param r red, linear
   * @param g green, linear
   * @param b blue, linear
   * @param a alpha
   * @return the texture
   */
  public static Texture solid(boolean cube, double r, double g, double b, double a) {
    Texture t =
        blank(
            1, 1, cube ? HarnessInterface.TEXTURE_LAYERS_CUBE : HarnessInterface.TEXTURE_LAYERS_2D);
    for (int layer = 0; layer < t.layers; layer++) t.set(layer, 0, 0, r, g, b, a);
    return t;
  }

  /** {@return whether it is a cube map, six layers} */
  public boolean isCube() {
    return layers == HarnessInterface.TEXTURE_LAYERS_CUBE;
  }

  /**
   * The texel at column {@code x}, row {@code y} of {@code layer}, as 4 floats.
   *
   * @param layer the layer, 0 for a 2D texture
   * @param x the column
   * @param y the row, 0 at {@code v = 0}
   * @return linear RGBA
   */
  public float[] texel(int layer, int x, int y) {
    float[] out = new float[4];
    System.arraycopy(rgba, index(layer, x, y), out, 0, 4);
    return out;
  }

  void set(int layer, int x, int y, double r, double g, double b, double a) {
    int i = index(layer, x, y);
    rgba[i] = (float) r;
    rgba[i + 1] = (float) g;
    rgba[i + 2] = (float) b;
    rgba[i + 3] = (float) a;
  }

  private int index(int layer, int x, int y) {
    return ((layer * height + y) * width + x) * 4;
  }

  /**
   * The texture file's bytes ({@link HarnessInterface#TEXTURE}), little endian.
   *
   * @return the bytes
   */
  public byte[] toBytes() {
    ByteBuffer b =
        HarnessInterface.TEXTURE.start(
            rgba.length * HarnessInterface.FLOAT_BYTES, width, height, layers);
    for (float f : rgba) b.putFloat(f);
    return b.array();
  }

  /**
   * Writes the texture file the harness reads.
   *
   * @param file where to write it
   * @throws IOException when it cannot be written
   */
  public void write(Path file) throws IOException {
    Files.write(file, toBytes());
  }
}
