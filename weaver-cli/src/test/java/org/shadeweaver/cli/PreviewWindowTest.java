package org.shadeweaver.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.BufferedReader;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.OutputStreamWriter;
import java.io.PrintStream;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code weaver preview} for real: a virtual X server ({@code Xvfb}), the preview started as a user
 * starts it, in its own JVM with {@code DISPLAY} set, its window rendered by the harness on
 * lavapipe. The picture the window presents (read back by the harness from its swapchain) must
 * equal {@code weaver render}'s PNG of the same tree and scene within 1/255; an edit to the tree
 * must change it, to the new tree's render, within a few seconds; a broken edit must print its
 * positioned diagnostic and leave the picture as it was. Skipped only where Xvfb is not installed
 * (scripts/test installs it, so CI always runs this).
 */
class PreviewWindowTest {
  @TempDir Path dir;

  /** Edit to picture on screen, on a loaded 2-core machine; the README's promise is a second. */
  private static final long REDRAW_SECONDS = 10;

  private static final Path HARNESS =
      Path.of("../render-tests/harness/build/weaver-render").toAbsolutePath().normalize();
  private static final Path EXAMPLES = Path.of("../examples").toAbsolutePath().normalize();

  private final List<Process> started = new ArrayList<>();
  private final BlockingQueue<String> stdout = new LinkedBlockingQueue<>();

  /** Every stdout line, kept: the queue above is consumed while waiting. */
  private final List<String> shownLines = new java.util.concurrent.CopyOnWriteArrayList<>();

  private final StringBuffer stderr = new StringBuffer();
  private Writer stdin;

  @AfterEach
  void stop() throws InterruptedException {
    for (Process p : started) {
      p.destroy();
      if (!p.waitFor(10, TimeUnit.SECONDS)) p.destroyForcibly().waitFor();
    }
  }

  @Test
  void theWindowShowsTheRenderAndFollowsEditsKeepingTheLastGoodPicture() throws Exception {
    int display = startXvfb();
    Path tree = dir.resolve("shade.tree");
    Path scene = dir.resolve("scene.scene");
    Files.copy(EXAMPLES.resolve("lambert/lambert.tree"), tree);
    Files.copy(EXAMPLES.resolve("blinn-phong/scene.scene"), scene);
    BufferedImage lambert = render(tree, scene, "lambert.png");

    // An atom folder the tree does not use: editing it must still weave again.
    Path atom = dir.resolve("atoms/Tint.atom");
    Files.createDirectories(atom.getParent());
    Files.writeString(
        atom,
        "!!! START Tint\n!!! @param c:VEC4_RGB\n!!! @return d:VEC4_RGB\nd = c;\n!!! END Tint\n");
    startPreview(display, tree, scene, "--atoms", atom.getParent().toString());
    int first = awaitShown(0, 120);
    BufferedImage shownLambert = capture("window-1.png");
    assertSameWithin1(lambert, shownLambert, "the window against weaver render (Lambert)");

    // An edit: the tree becomes Blinn-Phong, which adds a highlight.
    long edited = System.nanoTime();
    Files.copy(EXAMPLES.resolve("blinn-phong/blinn-phong.tree"), tree, REPLACE);
    int second = awaitShown(first, REDRAW_SECONDS);
    double seconds = (System.nanoTime() - edited) / 1e9;
    System.out.printf("preview: edit to picture on screen in %.2f s%n", seconds);
    BufferedImage shownBlinn = capture("window-2.png");
    assertTrue(differ(shownLambert, shownBlinn), "the edit did not change the picture");
    BufferedImage blinn = render(tree, scene, "blinn-phong.png");
    assertSameWithin1(blinn, shownBlinn, "the window against weaver render (Blinn-Phong)");

    // A broken edit: the diagnostic, positioned, and the same picture as before.
    int before = stderr.length();
    Files.writeString(tree, Files.readString(tree) + "node broken = NoSuchAtom\n");
    String diagnostics = awaitStderr(before, "kept the last good picture", REDRAW_SECONDS);
    assertTrue(
        diagnostics.contains(tree + ":15:6: error[T005]: node 'broken' uses unknown atom"),
        diagnostics);
    BufferedImage kept = capture("window-3.png");
    assertSameWithin1(shownBlinn, kept, "the picture after a broken edit");
    assertTrue(
        shownLines.stream().noneMatch(l -> l.startsWith("shown " + (second + 1) + " ")),
        "a broken edit was shown");

    // Fixed again: shown again.
    Files.copy(EXAMPLES.resolve("lambert/lambert.tree"), tree, REPLACE);
    awaitShown(second, REDRAW_SECONDS);
    assertSameWithin1(lambert, capture("window-4.png"), "the window after the fix");

    // V: the next --variant choice, woven as render weaves it with that option.
    send("key V");
    String line = awaitLine(l -> l.startsWith("shown "), REDRAW_SECONDS, "shown after key V");
    assertTrue(line.contains("(variant: per-vertex,"), line);
    BufferedImage perVertex = render(tree, scene, "per-vertex.png", "--variant", "per-vertex");
    assertSameWithin1(perVertex, capture("window-5.png"), "the window with --variant per-vertex");

    // A drag turns the camera: the same shaders bound again, a new picture; R resets it.
    send("key V"); // back through unguarded to no variant: the Lambert render again
    awaitLine(l -> l.contains("(variant: unguarded,"), REDRAW_SECONDS, "shown, unguarded");
    send("key V");
    awaitLine(l -> l.contains("(variant: none,"), REDRAW_SECONDS, "shown, no variant");
    assertSameWithin1(lambert, capture("window-6.png"), "the window with no variant again");
    long orbited = System.nanoTime();
    send("orbit 80 -30");
    awaitLine(l -> l.startsWith("shown "), REDRAW_SECONDS, "shown after orbit");
    System.out.printf(
        "preview: orbit to picture on screen in %.2f s%n", (System.nanoTime() - orbited) / 1e9);
    assertTrue(differ(lambert, capture("window-7.png")), "the orbit did not move the camera");
    send("key R");
    awaitLine(l -> l.startsWith("shown "), REDRAW_SECONDS, "shown after R");
    assertSameWithin1(lambert, capture("window-8.png"), "the window after R");

    // N: the next node's preview, as render --node shows it; N again until the output is back.
    send("key N");
    String nodeLine = awaitLine(l -> l.startsWith("shown "), REDRAW_SECONDS, "shown after key N");
    java.util.regex.Matcher view =
        java.util.regex.Pattern.compile("view: ([^)]+)\\)").matcher(nodeLine);
    assertTrue(view.find() && !view.group(1).equals("output"), nodeLine);
    BufferedImage node = render(tree, scene, "node.png", "--node", view.group(1));
    assertSameWithin1(node, capture("window-n.png"), "the window showing node " + view.group(1));
    for (int i = 0; i < 8 && !nodeLine.contains("view: output)"); i++) {
      send("key N");
      nodeLine = awaitLine(l -> l.startsWith("shown "), REDRAW_SECONDS, "shown after key N");
    }
    assertTrue(nodeLine.contains("view: output)"), nodeLine);
    assertSameWithin1(lambert, capture("window-o.png"), "the window back on the output");

    // The scene and the atom files are watched too.
    int beforeScene = awaitShownCount();
    Files.writeString(
        scene,
        Files.readString(scene)
            .replace("diffuseColor = 0.2,0.4,0.8", "diffuseColor = 0.9,0.5,0.1"));
    awaitShown(beforeScene, REDRAW_SECONDS);
    assertTrue(
        differ(lambert, capture("window-9.png")), "the scene edit did not change the picture");
    int beforeAtom = awaitShownCount();
    Files.writeString(atom, Files.readString(atom).replace("d = c;", "d = c * 0.5;"));
    awaitShown(beforeAtom, REDRAW_SECONDS);

    send("quit");
    Process preview = started.get(started.size() - 1);
    assertTrue(preview.waitFor(30, TimeUnit.SECONDS), "preview did not quit");
    assertEquals(0, preview.exitValue(), stderr.toString());
  }

  private static final java.nio.file.CopyOption REPLACE =
      java.nio.file.StandardCopyOption.REPLACE_EXISTING;

  /** Starts Xvfb on a free display (it picks one and prints it); returns the display number. */
  private int startXvfb() throws IOException, InterruptedException {
    String xvfb = onPath("Xvfb");
    if (xvfb == null) {
      if (System.getenv("CI") != null) fail("Xvfb is not installed (scripts/test installs xvfb)");
      Assumptions.abort(
          "Xvfb is not installed: no X server for the preview window (apt-get"
              + " install xvfb; scripts/test does)");
    }
    assertTrue(Files.isExecutable(HARNESS), "build the harness first: " + HARNESS);
    Process x =
        new ProcessBuilder(
                xvfb, "-displayfd", "1", "-screen", "0", "640x480x24", "-nolisten", "tcp")
            .redirectError(ProcessBuilder.Redirect.DISCARD)
            .start();
    started.add(x);
    BufferedReader r =
        new BufferedReader(new InputStreamReader(x.getInputStream(), StandardCharsets.US_ASCII));
    String line = r.readLine();
    if (line == null || !line.strip().matches("\\d+")) {
      fail("Xvfb is installed but did not start (it printed " + line + ")");
    }
    return Integer.parseInt(line.strip());
  }

  private static String onPath(String name) {
    for (String d : System.getenv().getOrDefault("PATH", "").split(":")) {
      Path p = Path.of(d.isEmpty() ? "." : d, name);
      if (Files.isExecutable(p)) return p.toString();
    }
    return null;
  }

  /** {@code weaver render} in this JVM, with the same harness the preview uses. */
  private BufferedImage render(Path tree, Path scene, String name, String... options)
      throws IOException {
    Path png = dir.resolve(name);
    List<String> args =
        new ArrayList<>(
            List.of("render", tree.toString(), "--scene", scene.toString(), "-o", png.toString()));
    args.addAll(List.of(options));
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    ByteArrayOutputStream err = new ByteArrayOutputStream();
    String before = System.getProperty("weaver.render");
    System.setProperty("weaver.render", HARNESS.toString());
    try {
      int code =
          Main.run(
              args.toArray(new String[0]),
              new PrintStream(out, true, StandardCharsets.UTF_8),
              new PrintStream(err, true, StandardCharsets.UTF_8));
      assertEquals(0, code, err.toString(StandardCharsets.UTF_8));
    } finally {
      if (before == null) System.clearProperty("weaver.render");
      else System.setProperty("weaver.render", before);
    }
    return ImageIO.read(png.toFile());
  }

  /** The preview in its own JVM, as the weaver script runs it, on the given display. */
  private void startPreview(int display, Path tree, Path scene, String... options)
      throws IOException {
    String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
    List<String> command =
        new ArrayList<>(
            List.of(
                java,
                "-Dweaver.render=" + HARNESS,
                "-cp",
                System.getProperty("java.class.path"),
                Main.class.getName(),
                "preview",
                tree.toString(),
                "--scene",
                scene.toString()));
    command.addAll(List.of(options));
    ProcessBuilder b = new ProcessBuilder(command);
    b.environment().put("DISPLAY", ":" + display);
    Process p = b.start();
    started.add(p);
    stdin = new OutputStreamWriter(p.getOutputStream(), StandardCharsets.UTF_8);
    pump(
        p.getInputStream(),
        line -> {
          stdout.add(line);
          shownLines.add(line);
        });
    pump(p.getErrorStream(), line -> stderr.append(line).append('\n'));
  }

  private static void pump(InputStream s, java.util.function.Consumer<String> sink) {
    Thread t =
        new Thread(
            () -> {
              try (BufferedReader r =
                  new BufferedReader(new InputStreamReader(s, StandardCharsets.UTF_8))) {
                for (String l = r.readLine(); l != null; l = r.readLine()) sink.accept(l);
              } catch (IOException e) {
                sink.accept("(read failed: " + e + ")");
              }
            });
    t.setDaemon(true);
    t.start();
  }

  private void send(String line) throws IOException {
    stdin.write(line + "\n");
    stdin.flush();
  }

  private static final Pattern SHOWN = Pattern.compile("shown (\\d+) .*");

  /** The generation of the newest {@code shown} line read so far (the queue keeps them all). */
  private int awaitShownCount() {
    int n = 0;
    for (String l : shownLines) {
      Matcher m = SHOWN.matcher(l);
      if (m.matches()) n = Math.max(n, Integer.parseInt(m.group(1)));
    }
    return n;
  }

  /** Waits for a {@code shown N} line with N above {@code after}; returns N. */
  private int awaitShown(int after, long seconds) throws InterruptedException {
    String line =
        awaitLine(
            l -> {
              Matcher m = SHOWN.matcher(l);
              return m.matches() && Integer.parseInt(m.group(1)) > after;
            },
            seconds,
            "shown N > " + after);
    Matcher m = SHOWN.matcher(line);
    assertTrue(m.matches());
    return Integer.parseInt(m.group(1));
  }

  private String awaitLine(java.util.function.Predicate<String> want, long seconds, String what)
      throws InterruptedException {
    long end = System.nanoTime() + seconds * 1_000_000_000L;
    while (System.nanoTime() < end) {
      String l = stdout.poll(100, TimeUnit.MILLISECONDS);
      if (l != null && want.test(l)) return l;
    }
    fail("no '" + what + "' line within " + seconds + " s; stderr:\n" + stderr);
    return null;
  }

  private String awaitStderr(int from, String text, long seconds) throws InterruptedException {
    long end = System.nanoTime() + seconds * 1_000_000_000L;
    while (System.nanoTime() < end) {
      String s = stderr.substring(from);
      if (s.contains(text)) return s;
      Thread.sleep(100);
    }
    fail("stderr never said '" + text + "' within " + seconds + " s:\n" + stderr.substring(from));
    return null;
  }

  /** The window's picture now, as the preview writes it. */
  private BufferedImage capture(String name) throws IOException, InterruptedException {
    Path png = dir.resolve(name);
    send("capture " + png);
    awaitLine(l -> l.equals("captured " + png), 30, "captured " + png);
    return ImageIO.read(png.toFile());
  }

  private static void assertSameWithin1(BufferedImage want, BufferedImage got, String what) {
    assertEquals(want.getWidth(), got.getWidth(), what + ": width");
    assertEquals(want.getHeight(), got.getHeight(), what + ": height");
    int worst = 0;
    for (int y = 0; y < want.getHeight(); y++) {
      for (int x = 0; x < want.getWidth(); x++) {
        int a = want.getRGB(x, y);
        int b = got.getRGB(x, y);
        for (int shift = 0; shift < 24; shift += 8) {
          int d = Math.abs(((a >> shift) & 0xff) - ((b >> shift) & 0xff));
          if (d > worst) worst = d;
          if (d > 1) {
            fail(
                String.format(
                    "%s: pixel (%d,%d) is %06x, expected %06x",
                    what, x, y, b & 0xffffff, a & 0xffffff));
          }
        }
      }
    }
    System.out.println(what + ": largest channel difference " + worst + "/255");
  }

  /** Whether more than 1% of the pixels differ by more than 4/255 in some channel. */
  private static boolean differ(BufferedImage a, BufferedImage b) {
    int count = 0;
    for (int y = 0; y < a.getHeight(); y++) {
      for (int x = 0; x < a.getWidth(); x++) {
        int p = a.getRGB(x, y);
        int q = b.getRGB(x, y);
        for (int shift = 0; shift < 24; shift += 8) {
          if (Math.abs(((p >> shift) & 0xff) - ((q >> shift) & 0xff)) > 4) {
            count++;
            break;
          }
        }
      }
    }
    return count > a.getWidth() * a.getHeight() / 100;
  }
}
