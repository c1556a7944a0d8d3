package org.shadeweaver.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.render.HarnessInterface.Attribute;
import org.shadeweaver.render.HarnessInterface.ExitCode;
import org.shadeweaver.render.HarnessInterface.Generated;
import org.shadeweaver.render.HarnessInterface.Header;

/**
 * The harness interface is written once, in {@link HarnessInterface}: the C header the harness
 * includes and the JSON its Python scripts read must be what it generates ({@code
 * -Dweaver.update=true} rewrites them, and still fails), no source of the harness, its scripts or
 * this module keeps its own copy of a file magic, the Java writers produce the layout it describes,
 * and the harness README (written by hand) agrees with it.
 */
class HarnessInterfaceTest {
  /** Surefire runs from the repository root. */
  private static final Path ROOT = Path.of("");

  @Test
  void theGeneratedHeaderAndJsonAreCurrent() throws IOException {
    List<String> stale = new ArrayList<>();
    for (Generated g : HarnessInterface.generated()) {
      String diff = g.staleness(ROOT);
      if (diff == null) continue;
      if (Boolean.getBoolean("weaver.update")) {
        g.write(ROOT);
        stale.add("rewrote " + g.file() + " (-Dweaver.update=true); review and commit it");
      } else {
        stale.add(g.file() + " differs from what HarnessInterface generates:\n" + diff);
      }
    }
    if (stale.isEmpty()) return;
    fail(
        String.join("\n", stale)
            + "\nRegenerate both with:\n  "
            + HarnessInterface.REGENERATE
            + "\n(or: java -cp render-tests/target/classes:weaver-core/target/classes:"
            + "atoms/target/classes org.shadeweaver.render.HarnessInterface --write)");
  }

  @Test
  void theCHarnessIncludesTheHeader() throws IOException {
    Path src = ROOT.resolve("render-tests/harness/src");
    assertTrue(
        Files.readString(src.resolve("inputs.h")).contains("#include \"harness_interface.h\""));
    assertTrue(Files.readString(src.resolve("app.h")).contains("#include \"harness_interface.h\""));
    for (String s : List.of("inputs.h", "app.h")) {
      String text = Files.readString(src.resolve(s));
      for (String name : List.of("VERTEX_STRIDE", "VERTEX_FLOATS", "EXIT_INPUT")) {
        assertTrue(
            !text.contains("#define " + name) && !text.contains(name + " = "),
            s + " defines " + name + " itself; it belongs to harness_interface.h");
      }
    }
  }

  /** Every file magic, as source code writes it, outside the one description and its outputs. */
  @Test
  void noOtherSourceWritesAFileMagic() throws IOException {
    List<Path> sources = new ArrayList<>();
    sources.addAll(files("render-tests/harness/src", ".c", ".h"));
    sources.addAll(files("render-tests/harness/tests", ".py"));
    sources.addAll(files("render-tests/src/main/java", ".java"));
    sources.add(ROOT.resolve("scripts/bench-report"));
    List<Path> allowed =
        List.of(
            ROOT.resolve(HarnessInterface.HEADER),
            ROOT.resolve(
                "render-tests/src/main/java/org/shadeweaver/render/HarnessInterface.java"));
    List<String> copies = new ArrayList<>();
    for (Path p : sources) {
      if (allowed.contains(p) || !Files.exists(p)) continue;
      String text = Files.readString(p, StandardCharsets.UTF_8);
      for (Header h : HarnessInterface.headers()) {
        // "WVMESH1\0" in C, Java and Python source text.
        if (text.contains(h.magicText())) copies.add(p + " writes " + h.magicText());
      }
    }
    assertTrue(
        copies.isEmpty(),
        "copies of the harness's file magics (use HarnessInterface, "
            + "harness_interface.h or harness_interface.json instead):\n"
            + String.join("\n", copies));
  }

  @Test
  void theVertexLayoutIsWeaverCoresAndPacked() {
    assertEquals(Profile.MESH_ATTRIBUTES.size(), Attribute.values().length);
    int offset = 0;
    for (Attribute a : Attribute.values()) {
      assertEquals(Profile.MESH_ATTRIBUTES.get(a.global()), a.location(), a.global());
      assertEquals(offset, a.offset(), a.global());
      offset += a.components();
    }
    assertEquals(12, HarnessInterface.VERTEX_FLOATS);
    assertEquals(48, HarnessInterface.VERTEX_STRIDE);
    assertEquals(HarnessInterface.VERTEX_FLOATS, Mesh.STRIDE);
    assertEquals("VK_FORMAT_R32G32B32A32_SFLOAT", Attribute.TANGENT.vulkanFormat());
    assertEquals("VK_FORMAT_R32G32_SFLOAT", Attribute.TEXCOORD.vulkanFormat());
  }

  @Test
  void theJavaWritersWriteTheDescribedHeaders() {
    Mesh quad = MeshBuilder.plane(2, 1);
    byte[] mesh = quad.toBytes();
    Header m = HarnessInterface.MESH;
    assertTrue(m.matches(mesh));
    assertEquals(quad.vertexCount(), m.field(mesh, "vertexCount"));
    assertEquals(quad.indices().length, m.field(mesh, "indexCount"));
    assertEquals(
        m.headerBytes()
            + quad.vertexCount() * HarnessInterface.VERTEX_STRIDE
            + quad.indices().length * HarnessInterface.INDEX_BYTES,
        mesh.length);
    ByteBuffer b = ByteBuffer.wrap(mesh).order(ByteOrder.LITTLE_ENDIAN);
    int second = m.headerBytes() + HarnessInterface.VERTEX_STRIDE;
    for (Attribute a : Attribute.values()) {
      double[] want = quad.attribute(1, a);
      for (int k = 0; k < a.components(); k++) {
        assertEquals((float) want[k], b.getFloat(second + a.byteOffset() + 4 * k), a.key());
      }
    }

    Texture cube = Texture.solid(true, 1, 0.5, 0.25, 1);
    byte[] tex = cube.toBytes();
    Header t = HarnessInterface.TEXTURE;
    assertTrue(t.matches(tex));
    assertEquals(1, t.field(tex, "width"));
    assertEquals(HarnessInterface.TEXTURE_LAYERS_CUBE, t.field(tex, "layers"));
    assertEquals(
        t.headerBytes() + HarnessInterface.TEXTURE_LAYERS_CUBE * HarnessInterface.TEXEL_BYTES,
        tex.length);
  }

  @Test
  void anImageRoundTripsThroughTheDescribedHeader(@org.junit.jupiter.api.io.TempDir Path dir)
      throws IOException {
    Header h = HarnessInterface.IMAGE;
    float[] rgba = {1, 2, 3, 4, 5, 6, 7, 8};
    ByteBuffer b = h.start(rgba.length * 4, 2, 1);
    for (float f : rgba) b.putFloat(f);
    Path file = Files.write(dir.resolve("x.img"), b.array());
    RenderedImage image = RenderedImage.read(file);
    assertEquals(2, image.width());
    assertArrayEquals(rgba, image.rgba());
    Files.write(file, new byte[] {'W', 'V'});
    IOException e =
        org.junit.jupiter.api.Assertions.assertThrows(
            IOException.class, () -> RenderedImage.read(file));
    assertTrue(e.getMessage().endsWith("not a WVIMG1 image"), e.getMessage());
  }

  @Test
  void theUsageTextListsTheExitCodesAsBefore() {
    assertEquals(
        List.of(
            "exit codes: 0 ok, 1 bad input, 2 bad usage, 3 Vulkan failure, 4 missing layer/driver,",
            "            5 validation messages"),
        HarnessInterface.exitCodesText());
    assertEquals("\"WVMESH1\\0\"", HarnessInterface.cString(HarnessInterface.MESH.magic()));
    assertEquals("\"a\\0001\"", HarnessInterface.cString("a\0001"));
  }

  @Test
  void theDiffShowsWhatChanged() {
    String d = HarnessInterface.diff("f", "a\nb\nc\n", "a\nB\nc\n");
    assertTrue(d.contains("- b\n+ B\n"), d);
  }

  /** The README's hand-written tables and pipeline notes say what the description says. */
  @Test
  void theHarnessReadmeAgrees() throws IOException {
    String readme =
        Files.readString(ROOT.resolve("render-tests/harness/README.md")).replaceAll("\\s+", " ");
    List<String> want = new ArrayList<>();
    for (Header h : HarnessInterface.headers()) {
      StringBuilder line = new StringBuilder("`\"" + h.magicText() + "\"`");
      for (String f : h.fields()) line.append(", u32 ").append(f);
      want.add(line.toString());
    }
    want.add("vertexCount×" + HarnessInterface.VERTEX_FLOATS + " f32");
    want.add(HarnessInterface.VERTEX_STRIDE + " bytes per vertex");
    for (Attribute a : Attribute.values()) {
      want.add(a.location() + " " + a.key() + " " + a.glslType());
      if (a.byteOffset() > 0) want.add("(" + a.byteOffset() + ")");
    }
    want.add("Descriptor set " + HarnessInterface.DESCRIPTOR_SET + " only");
    want.add("Binding " + HarnessInterface.VERTEX_UNIFORMS_BINDING + " = the `--vs-uniforms`");
    want.add("binding " + HarnessInterface.FRAGMENT_UNIFORMS_BINDING + " = the `--fs-uniforms`");
    want.add("uniform block at binding " + HarnessInterface.SHADOW_UNIFORMS_BINDING);
    HarnessInterface.Timings t = HarnessInterface.TIMINGS;
    want.add("`" + t.frame() + " I " + t.cpu() + " X " + t.gpu() + " Y`");
    want.add("`" + t.gpu() + " " + t.noGpu() + "`");
    want.add("`" + t.median() + " X`");
    for (ExitCode e : ExitCode.values()) want.add("| " + e.code() + " | ");
    List<String> missing = want.stream().filter(w -> !readme.contains(w)).toList();
    assertTrue(
        missing.isEmpty(),
        "render-tests/harness/README.md does not say (or no longer says"
            + " it as HarnessInterface does): "
            + missing);
  }

  private static List<Path> files(String dir, String... endings) throws IOException {
    try (Stream<Path> s = Files.walk(ROOT.resolve(dir))) {
      return s.filter(Files::isRegularFile)
          .filter(p -> Stream.of(endings).anyMatch(e -> p.toString().endsWith(e)))
          .toList();
    }
  }
}
