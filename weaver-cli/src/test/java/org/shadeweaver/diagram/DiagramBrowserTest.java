package org.shadeweaver.diagram;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.shadeweaver.cli.Main;
import org.shadeweaver.tree.TreeNode;

/**
 * {@code weaver diagram --woven --html} opened in a real browser, headless Chromium (the Debian
 * package {@code chromium}, which scripts/test installs; a missing browser fails this test, it
 * never skips). The page's DOM after rendering must hold every node's text and every feature
 * outline with a rendered size, and the screenshot must show the outlines: around Fresnel, which
 * two features share, both rings, nested at their own offsets.
 */
class DiagramBrowserTest {
  /** Records each box's and outline's rendered rectangle in the DOM, for --dump-dom to show. */
  private static final String PROBE =
      """
      <script>
      for (const e of document.querySelectorAll('.node, .coercion, .global, .feature-outline')) {
        const box = e.tagName === 'g' ? e.querySelector('rect') : e;
        const r = box.getBoundingClientRect();
        e.setAttribute('data-rendered', [r.left, r.top, r.width, r.height].map(Math.round).join(','));
      }
      for (const img of document.querySelectorAll('.preview img')) {
        const r = img.getBoundingClientRect();
        const box = [r.left + img.clientLeft, r.top + img.clientTop, img.clientWidth, img.clientHeight];
        img.setAttribute('data-rendered', box.map(Math.round).join(','));
        img.setAttribute('data-decoded', img.complete + ',' + img.naturalWidth + ',' + img.naturalHeight);
      }
      const svg = document.querySelector('svg.tree-diagram').getBoundingClientRect();
      document.body.setAttribute('data-svg', [svg.right, svg.bottom].map(Math.ceil).join(','));
      const page = document.documentElement;
      document.body.setAttribute('data-page', [page.scrollWidth, page.scrollHeight].join(','));
      </script>
      """;

  @Test
  void chromiumDrawsEveryNodeAndEveryFeatureOutline(@TempDir Path dir) throws Exception {
    String chromium = chromium();
    // The page renders each node's preview with the harness (built by scripts/test).
    System.setProperty("weaver.render", "../render-tests/harness/build/weaver-render");
    Path page = dir.resolve("bumpy-glass.html");
    ByteArrayOutputStream err = new ByteArrayOutputStream();
    int code =
        Main.run(
            new String[] {
              "diagram",
              TreeDiagramTest.BUMPY_GLASS.toString(),
              "-o",
              page.toString(),
              "--woven",
              "--html"
            },
            new PrintStream(new ByteArrayOutputStream()),
            new PrintStream(err, true, StandardCharsets.UTF_8));
    assertEquals(Main.OK, code, err.toString(StandardCharsets.UTF_8));
    TreeDiagramTest.Woven glass = TreeDiagramTest.Woven.of(TreeDiagramTest.BUMPY_GLASS);

    Path probed = dir.resolve("probed.html");
    Files.writeString(probed, Files.readString(page).replace("</body>", PROBE + "</body>"));
    String dom = run(chromium, dir, "--dump-dom", probed.toUri().toString());

    Map<String, int[]> nodes = rendered(dom, "<g class=\"node\" data-key=\"n:([^\"]+)\"");
    Map<String, int[]> coercions = rendered(dom, "<g class=\"coercion\" data-key=\"(c:\\d+)\"");
    Map<String, int[]> outlines =
        rendered(dom, "<rect class=\"feature-outline\" data-feature=\"([^\"]+)\"");
    for (TreeNode n : glass.tree().nodes()) {
      int[] r = nodes.get(n.id());
      assertTrue(r != null && r[2] > 20 && r[3] > 20, "node " + n.id() + " rendered: " + dom);
      assertTrue(dom.contains(">" + n.id() + "</text>"), "text of " + n.id());
      assertTrue(dom.contains(">" + n.atom() + "</text>"), "atom of " + n.id());
    }
    assertEquals(7, coercions.size(), "every coercion rendered");
    assertEquals(Set.of("Parallax mapping", "Reflection", "Refraction"), outlines.keySet());
    for (int[] r : outlines.values()) assertTrue(r[2] > 100 && r[3] > 100, "outline rendered");
    assertEquals(
        glass.result().program().nodes().size(),
        count(dom, "<tr id=\"node-"),
        "a table row per woven node");

    // Every woven tree node has its preview beside the diagram, decoded at 128x128.
    Map<String, int[]> previews = rendered(dom, "<img alt=\"preview of node ([^\"]+)\"");
    Set<String> woven = new HashSet<>();
    for (var n : glass.result().program().nodes()) if (n.treeId() != null) woven.add(n.treeId());
    assertEquals(woven, previews.keySet(), "a preview per woven node");
    Map<String, String> decoded = attribute(dom, "data-decoded");
    for (Map.Entry<String, int[]> e : previews.entrySet()) {
      int[] r = e.getValue();
      assertTrue(r[2] == 128 && r[3] == 128, "preview of " + e.getKey() + " shown at 128x128");
      assertEquals(
          "true,128,128", decoded.get(e.getKey()), "preview of " + e.getKey() + " decoded");
    }

    int[] size = ints(match(dom, "data-page=\"([\\d,]+)\""));
    Path png = dir.resolve("bumpy-glass.png");
    run(
        chromium,
        dir,
        "--screenshot=" + png,
        "--window-size=" + (size[0] + 40) + "," + (size[1] + 40),
        page.toUri().toString());
    BufferedImage image = ImageIO.read(png.toFile());
    assertTrue(image != null, "a PNG screenshot");
    assertNotBlank(image);
    // The screenshot shows each preview's own pixels where the page put it.
    Map<String, BufferedImage> pngs = thumbnails(Files.readString(page));
    for (Map.Entry<String, int[]> e : previews.entrySet()) {
      BufferedImage thumb = pngs.get(e.getKey());
      int[] r = e.getValue();
      int same = 0;
      for (int k = 0; k < 9; k++) {
        int tx = 16 + (k % 3) * 48, ty = 16 + (k / 3) * 48;
        int shown = image.getRGB(r[0] + tx, r[1] + ty) & 0xffffff;
        if (near(shown, String.format("#%06x", thumb.getRGB(tx, ty) & 0xffffff))) same++;
      }
      assertEquals(9, same, "preview of " + e.getKey() + " drawn in the screenshot");
    }
    for (int f = 0; f < 3; f++) {
      assertTrue(
          pixels(image, FeatureOutlines.color(f)) > 300,
          "outline of feature " + f + " drawn in " + FeatureOutlines.color(f));
    }
    // Fresnel, in Reflection (blue, 10 px out) and Refraction (green, 14 px out): walking left
    // from the box's left edge at its middle, the blue ring comes first, then the green one.
    int[] fresnel = nodes.get("reflection.fresnel");
    int y = fresnel[1] + fresnel[3] / 2;
    int blue = firstRingLeftOf(image, fresnel[0], y, FeatureOutlines.color(1));
    int green = firstRingLeftOf(image, fresnel[0], y, FeatureOutlines.color(2));
    assertTrue(blue >= 8 && blue <= 11, "Reflection ring ~10 px left of Fresnel: " + blue);
    assertTrue(green >= 12 && green <= 15, "Refraction ring ~14 px left of Fresnel: " + green);
  }

  /** Each preview image on the page, decoded from its data URI, by node id. */
  private static Map<String, BufferedImage> thumbnails(String html) throws IOException {
    Map<String, BufferedImage> out = new HashMap<>();
    Matcher m =
        Pattern.compile(
                "<img alt=\"preview of node ([^\"]+)\" src=\"data:image/png;base64,([^\"]+)\"")
            .matcher(html);
    while (m.find()) {
      byte[] png = java.util.Base64.getDecoder().decode(m.group(2));
      out.put(m.group(1), ImageIO.read(new java.io.ByteArrayInputStream(png)));
    }
    return out;
  }

  /** A preview's attribute value by node id, from the probed DOM. */
  private static Map<String, String> attribute(String dom, String name) {
    Map<String, String> found = new HashMap<>();
    Matcher m =
        Pattern.compile("<img alt=\"preview of node ([^\"]+)\"[^>]*" + name + "=\"([^\"]+)\"")
            .matcher(dom);
    while (m.find()) found.put(m.group(1), m.group(2));
    return found;
  }

  /** The browser: -Dweaver.chromium, else chromium or chromium-browser on PATH; else a failure. */
  static String chromium() {
    String configured = System.getProperty("weaver.chromium");
    if (configured != null) {
      if (!Files.isExecutable(Path.of(configured)))
        fail("-Dweaver.chromium=" + configured + " is not an executable");
      return configured;
    }
    for (String dir : System.getenv().getOrDefault("PATH", "").split(File.pathSeparator)) {
      for (String name : List.of("chromium", "chromium-browser")) {
        if (Files.isExecutable(Path.of(dir, name))) return Path.of(dir, name).toString();
      }
    }
    fail(
        "headless Chromium is needed to test the diagram page and was not found on PATH"
            + " (chromium, chromium-browser): install the Debian package 'chromium'"
            + " (apt-get install chromium; scripts/test does), or give -Dweaver.chromium=PATH");
    return null;
  }

  /** Runs headless Chromium with its own profile folder; returns its stdout. */
  private static String run(String chromium, Path dir, String... args)
      throws IOException, InterruptedException {
    List<String> command =
        new ArrayList<>(
            List.of(
                chromium,
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--hide-scrollbars",
                "--no-first-run",
                "--force-device-scale-factor=1",
                "--user-data-dir=" + dir.resolve("profile")));
    command.addAll(List.of(args));
    Path log = dir.resolve("chromium.log");
    Process p = new ProcessBuilder(command).redirectError(log.toFile()).start();
    byte[] out = p.getInputStream().readAllBytes();
    if (!p.waitFor(120, TimeUnit.SECONDS)) {
      p.destroyForcibly();
      fail("chromium did not finish in 120 s: " + command);
    }
    assertEquals(0, p.exitValue(), "chromium failed: " + command + "\n" + Files.readString(log));
    return new String(out, StandardCharsets.UTF_8);
  }

  /** Element key to its rendered rectangle (left, top, width, height) from the probe. */
  private static Map<String, int[]> rendered(String dom, String start) {
    Map<String, int[]> found = new HashMap<>();
    Matcher m = Pattern.compile(start + "[^>]*data-rendered=\"([-\\d,]+)\"").matcher(dom);
    while (m.find()) found.put(m.group(1), ints(m.group(2)));
    return found;
  }

  private static void assertNotBlank(BufferedImage image) {
    Set<Integer> colors = new HashSet<>();
    long ink = 0;
    for (int y = 0; y < image.getHeight(); y++) {
      for (int x = 0; x < image.getWidth(); x++) {
        int rgb = image.getRGB(x, y) & 0xffffff;
        colors.add(rgb);
        if (rgb != 0xffffff) ink++;
      }
    }
    assertTrue(colors.size() > 20, "the screenshot has " + colors.size() + " colours");
    assertTrue(
        ink > image.getWidth() * (long) image.getHeight() / 50, "ink on the screenshot: " + ink);
  }

  private static long pixels(BufferedImage image, String color) {
    long n = 0;
    for (int y = 0; y < image.getHeight(); y++) {
      for (int x = 0; x < image.getWidth(); x++) if (near(image.getRGB(x, y), color)) n++;
    }
    return n;
  }

  /** How many pixels left of {@code x} the first pixel of that colour is, on row {@code y}. */
  private static int firstRingLeftOf(BufferedImage image, int x, int y, String color) {
    for (int d = 1; d <= 30 && x - d >= 0; d++) if (near(image.getRGB(x - d, y), color)) return d;
    return -1;
  }

  private static boolean near(int rgb, String color) {
    int c = Integer.parseInt(color.substring(1), 16);
    int dr = ((rgb >> 16) & 0xff) - ((c >> 16) & 0xff);
    int dg = ((rgb >> 8) & 0xff) - ((c >> 8) & 0xff);
    int db = (rgb & 0xff) - (c & 0xff);
    return dr * dr + dg * dg + db * db < 40 * 40;
  }

  private static int count(String text, String part) {
    int n = 0;
    for (int i = text.indexOf(part); i >= 0; i = text.indexOf(part, i + 1)) n++;
    return n;
  }

  private static String match(String text, String regex) {
    Matcher m = Pattern.compile(regex).matcher(text);
    assertTrue(m.find(), regex + " in " + text);
    return m.group(1);
  }

  private static int[] ints(String csv) {
    String[] parts = csv.split(",");
    int[] values = new int[parts.length];
    for (int i = 0; i < parts.length; i++) values[i] = Integer.parseInt(parts[i]);
    return values;
  }
}
