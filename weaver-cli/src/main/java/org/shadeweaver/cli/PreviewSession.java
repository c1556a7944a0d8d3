package org.shadeweaver.cli;

import java.awt.image.BufferedImage;
import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.function.UnaryOperator;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.render.HarnessInterface.Control;
import org.shadeweaver.render.HarnessWindow;
import org.shadeweaver.render.RenderInputs;
import org.shadeweaver.render.RenderJob;
import org.shadeweaver.render.RenderedImage;
import org.shadeweaver.render.Scene;
import org.shadeweaver.render.SceneParser;
import org.shadeweaver.render.TextureKind;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.tree.ImportPolicy;

/**
 * The live preview's loop. One thread does everything: every 50 ms it takes the harness window's
 * events (a picture shown or captured, mouse, keys) and the commands on stdin; every 200 ms it
 * looks at the files the last build read ({@link WatchedFiles}). A change weaves again into a new
 * generation folder and, when that succeeds, tells the window to load it; when it fails, the
 * diagnostics are printed and the window keeps its picture. Mouse moves only bind the scene again
 * with the orbited camera and the same SPIR-V ({@link #rebind}), one generation at a time so a drag
 * never queues up stale pictures.
 */
final class PreviewSession {
  /** The view key N starts from: the tree's output. */
  static final String OUTPUT_VIEW = "output";

  /** What the window's first acknowledgement names: the inputs it was started with. */
  private static final String COMMAND_LINE = "command-line";

  private static final long POLL_MILLIS = 50;
  private static final long WATCH_MILLIS = 200;

  private final PrintStream out;
  private final PrintStream err;
  private final Options options;
  private final WeaveOptions weaving;
  private final Path tree;
  private final Path scenePath;
  private final Path harness;
  private final int width;
  private final int height;
  private final InputStream input;

  private AtomLibrary library;
  private List<List<String>> variantChoices;
  private int variantIndex;
  private List<String> views = List.of(OUTPUT_VIEW);
  private int viewIndex;
  private Orbit orbit = Orbit.NONE;

  private HarnessWindow window;
  private Path work;
  private int generation;
  private final TreeMap<Integer, Path> generations = new TreeMap<>();

  /** The load the window has not yet acknowledged (its arguments file), or null. */
  private String awaiting;

  private int awaitingGeneration;
  private boolean cameraMoved;

  /** The newest build the window was told to load: what a camera move binds again. */
  private RenderJob.Prepared last;

  /** The last build did not weave: the window shows an older picture. */
  private boolean failing;

  private WatchedFiles watched;
  private final Map<String, Path> captures = new HashMap<>();
  private int captureCount;
  private final BlockingQueue<String> commands = new LinkedBlockingQueue<>();

  PreviewSession(
      PrintStream out,
      PrintStream err,
      InputStream input,
      Options options,
      WeaveOptions weaving,
      Path tree,
      Path scenePath,
      Path harness,
      int width,
      int height) {
    this.out = out;
    this.err = err;
    this.input = input;
    this.options = options;
    this.weaving = weaving;
    this.tree = tree;
    this.scenePath = scenePath;
    this.harness = harness;
    this.width = width;
    this.height = height;
  }

  /** Runs until the window is closed, Q is pressed or quit is read; returns the exit code. */
  int run(AtomLibrary loaded) throws IOException, InterruptedException {
    library = loaded;
    variantChoices = variantChoices(loaded);
    work = Files.createTempDirectory("weaver-preview");
    startReadingCommands();
    try {
      return loop();
    } finally {
      if (window != null) window.close();
      deleteTree(work);
    }
  }

  private int loop() throws IOException, InterruptedException {
    out.println(
        "preview: "
            + tree
            + " with "
            + scenePath
            + "; drag to orbit, scroll to zoom, V next variant, N next node, R reset, Q quit");
    build(false);
    long nextWatch = System.nanoTime() + WATCH_MILLIS * 1_000_000;
    while (true) {
      if (window != null && !window.alive()) return ended();
      HarnessWindow.Event e = window == null ? null : window.poll(POLL_MILLIS);
      if (window == null) Thread.sleep(POLL_MILLIS);
      for (; e != null; e = window.poll(0)) {
        if (!handle(e)) return quit();
      }
      for (String c = commands.poll(); c != null; c = commands.poll()) {
        if (!command(c)) return quit();
      }
      if (System.nanoTime() >= nextWatch) {
        nextWatch = System.nanoTime() + WATCH_MILLIS * 1_000_000;
        if (watched.changed()) build(true);
      }
      // While the files do not weave, moving the camera would only repeat their diagnostics.
      if (cameraMoved && awaiting == null && !failing) rebind();
    }
  }

  /** Carries out one event of the window; false to quit. */
  private boolean handle(HarnessWindow.Event e) throws IOException, InterruptedException {
    switch (e.kind()) {
      case LOADED -> shown(e.arguments());
      case CAPTURED -> captured(e.arguments());
      case ORBIT -> {
        double[] d = numbers(e.arguments());
        if (d.length == 2) orbit = orbit.drag(d[0], d[1]);
        cameraMoved = true;
      }
      case ZOOM -> {
        double[] d = numbers(e.arguments());
        if (d.length == 1) orbit = orbit.scroll(d[0]);
        cameraMoved = true;
      }
      case KEY -> {
        return key(e.arguments());
      }
      default -> {
        // Commands never come back as events.
      }
    }
    return true;
  }

  /** A key pressed in the window, or named by a {@code key} command; false to quit. */
  private boolean key(String name) throws IOException {
    switch (name.toUpperCase(Locale.ROOT)) {
      case "V" -> {
        variantIndex = (variantIndex + 1) % variantChoices.size();
        build(false);
      }
      case "N" -> {
        String shown = views.get(viewIndex);
        views = nodeViews();
        int at = views.indexOf(shown);
        viewIndex = ((at < 0 ? 0 : at) + 1) % views.size();
        build(false);
      }
      case "R" -> {
        orbit = Orbit.NONE;
        cameraMoved = true;
      }
      case "Q", "ESCAPE" -> {
        return false;
      }
      default -> {
        // Other keys do nothing.
      }
    }
    return true;
  }

  /** One line of stdin; false to quit. */
  private boolean command(String line) throws IOException, InterruptedException {
    String l = line.strip();
    if (l.equals("quit")) return false;
    // The window's own events, for scripts: key NAME, orbit DX DY, zoom STEPS.
    for (Control c : List.of(Control.KEY, Control.ORBIT, Control.ZOOM)) {
      String args = c.argumentsOf(l);
      if (args != null) return handle(new HarnessWindow.Event(c, args.strip()));
    }
    if (l.startsWith("capture ")) {
      Path png = Path.of(l.substring(8).strip());
      if (window == null) {
        err.println("preview: nothing is shown yet, so nothing to capture");
        return true;
      }
      Path raw = work.resolve("capture-" + ++captureCount + ".img");
      captures.put(raw.toString(), png);
      window.capture(raw);
      return true;
    }
    if (!l.isEmpty())
      err.println("preview: unknown command '" + l + "' (capture FILE.png, key NAME, quit)");
    return true;
  }

  /**
   * Weaves and binds again, and shows the result; {@code reloadAtoms} when a file changed (the atom
   * files may be among them). On failure prints the diagnostics and keeps the picture.
   */
  private void build(boolean reloadAtoms) throws IOException {
    Report report = new Report(err);
    cameraMoved = false; // this build takes the orbit as it is now
    Set<Path> files = new LinkedHashSet<>(List.of(tree, scenePath));
    boolean shown = false;
    try {
      if (reloadAtoms) reloadLibrary(report);
      Diagnostics d = new Diagnostics();
      Scene scene = report.hasErrors() ? null : new SceneParser(d).read(scenePath);
      if (scene != null && !d.hasErrors()) {
        files.addAll(pictures(scene));
        scene = scene.withCamera(orbit.apply(scene.camera()));
        Path dir = work.resolve("gen-" + ++generation);
        generations.put(generation, dir);
        RenderJob.Prepared p =
            RenderJob.prepare(new Weaver(library), tree, scene, jobOptions(files), dir, d);
        report.add(d.list());
        if (p != null && !report.hasErrors()) {
          show(p, dir);
          last = p;
          shown = true;
        }
      } else {
        report.add(d.list());
      }
    } finally {
      watched = new WatchedFiles(files, options.atomFolders);
    }
    failing = !shown;
    if (!shown) {
      report.finish();
      err.println(
          "preview: "
              + (window == null
                  ? "nothing to show yet; waiting for a change"
                  : "kept the last good picture"));
      err.flush();
    }
  }

  /**
   * The camera moved: the same shaders, the scene bound again with the orbited camera. No weave and
   * no glslang run (the slow part of a build), so a drag redraws in the time binding and the
   * harness's load take. Anything else that went wrong falls back to a whole build, which reports.
   */
  private void rebind() throws IOException {
    cameraMoved = false;
    Diagnostics d = new Diagnostics();
    Scene scene = last == null ? null : new SceneParser(d).read(scenePath);
    if (scene == null || d.hasErrors()) {
      build(false);
      return;
    }
    scene = scene.withCamera(orbit.apply(scene.camera()));
    if (width > 0) scene = scene.withSize(width, height);
    Path dir = work.resolve("gen-" + ++generation);
    generations.put(generation, dir);
    Files.createDirectories(dir);
    RenderInputs inputs =
        RenderInputs.prepare(
            scene, last.weave().vertex().shaderInterface(), last.weave().shaderInterface(), dir, d);
    if (inputs == null || d.hasErrors()) {
      build(false);
      return;
    }
    // Copied: the older generation's folder goes once this one is shown.
    Path vert = Files.copy(last.vertex(), dir.resolve(last.vertex().getFileName()));
    Path frag = Files.copy(last.fragment(), dir.resolve(last.fragment().getFileName()));
    last = new RenderJob.Prepared(inputs, vert, frag, last.weave());
    show(last, dir);
  }

  private void reloadLibrary(Report report) {
    AtomLibrary loaded = options.load(report);
    if (loaded == null) return;
    library = loaded;
    variantChoices = variantChoices(loaded);
    variantIndex = Math.min(variantIndex, variantChoices.size() - 1);
  }

  /** The weave options, the variant chosen, the view; every import is added to {@code files}. */
  private RenderJob.Options jobOptions(Set<Path> files) {
    List<String> variants = variantChoices.get(variantIndex);
    String view = views.get(viewIndex);
    UnaryOperator<WeaveRequest> w =
        r -> {
          WeaveRequest q = weaving.apply(r).withVariants(variants);
          ImportPolicy base = q.imports() == null ? ImportPolicy.relative() : q.imports();
          ImportPolicy recording =
              (importer, name) -> {
                ImportPolicy.Resolution found = base.resolve(importer, name);
                if (found.file() != null) files.add(found.file());
                return found;
              };
          return forView(q.withImports(recording), view);
        };
    return new RenderJob.Options(harness, width, height, 1, false, weaving.unitaryOrNull(), w);
  }

  /**
   * The views key N cycles through: the output first, then every node the output depends on, in the
   * order the woven program computes them (as {@code weaver render --nodes} lists them). Read again
   * at each press, so an edited tree's nodes are offered; only the output when the tree does not
   * weave now.
   */
  private List<String> nodeViews() {
    List<String> out = new java.util.ArrayList<>(List.of(OUTPUT_VIEW));
    List<String> ids =
        NodePreviews.nodesOf(
            new Weaver(library),
            weaving.apply(WeaveRequest.of(tree)),
            new org.shadeweaver.source.Diagnostics());
    if (ids != null) out.addAll(ids);
    return out;
  }

  /**
   * The request showing {@code view}: the output as it is; a node as {@code weaver render --node}
   * shows it (that node as the output, through a preview atom when it is no colour).
   */
  private static WeaveRequest forView(WeaveRequest request, String view) {
    return OUTPUT_VIEW.equals(view) ? request : request.withOutput(view);
  }

  private void show(RenderJob.Prepared p, Path dir) throws IOException {
    List<String> args = p.arguments(dir.resolve("window.img"));
    if (window == null) {
      window = HarnessWindow.open(harness, args);
      awaiting = COMMAND_LINE;
    } else {
      Path file = dir.resolve("harness.args");
      window.load(args, file);
      awaiting = file.toString();
    }
    awaitingGeneration = generation;
  }

  /** The window shows the inputs of {@code arguments}: the newest load is on screen. */
  private void shown(String arguments) throws IOException {
    if (!arguments.equals(awaiting)) return; // an older load, already superseded
    awaiting = null;
    List<String> variants = variantChoices.get(Math.min(variantIndex, variantChoices.size() - 1));
    out.println(
        "shown "
            + awaitingGeneration
            + " (variant: "
            + (variants.isEmpty() ? "none" : String.join(",", variants))
            + ", view: "
            + views.get(viewIndex)
            + ")");
    out.flush();
    // Older generations are loaded and replaced; their files are no longer read.
    for (Path old : new ArrayList<>(generations.headMap(awaitingGeneration).values())) {
      deleteTree(old);
    }
    generations.headMap(awaitingGeneration).clear();
  }

  /** {@code FILE ENCODING}: the window's picture is in FILE; written as the PNG asked for. */
  private void captured(String arguments) throws IOException {
    int space = arguments.lastIndexOf(' ');
    String raw = space < 0 ? arguments : arguments.substring(0, space);
    Path png = captures.remove(raw);
    if (png == null) return;
    RenderedImage shot = RenderedImage.read(Path.of(raw));
    BufferedImage img = new BufferedImage(shot.width(), shot.height(), BufferedImage.TYPE_INT_RGB);
    for (int y = 0; y < shot.height(); y++) {
      for (int x = 0; x < shot.width(); x++) {
        float[] c = shot.pixel(x, y); // already encoded for display: each value a byte over 255
        int rgb = 0;
        for (int k = 0; k < 3; k++) rgb = (rgb << 8) | Math.round(c[k] * 255f);
        img.setRGB(x, y, rgb);
      }
    }
    Files.deleteIfExists(Path.of(raw));
    if (!ImageIO.write(img, "png", png.toFile())) throw new IOException("no PNG writer");
    out.println("captured " + png);
    out.flush();
  }

  /** The window ended without being asked: closed by the user, or the harness failed. */
  private int ended() throws InterruptedException {
    int code = window.exitCode();
    if (code == 0) return Main.OK;
    err.println("weaver: the preview window ended (weaver-render exit " + code + "):");
    err.println(window.output().strip());
    return switch (code) {
      case 1 -> Main.BAD_INPUT;
      case 4 -> Main.TOOL_MISSING;
      default -> Main.INTERNAL;
    };
  }

  private int quit() throws IOException {
    if (window != null) window.close();
    window = null;
    return Main.OK;
  }

  /** The --variant choices V cycles through: those given, none, then each variant alone. */
  private List<List<String>> variantChoices(AtomLibrary lib) {
    List<List<String>> c = new ArrayList<>();
    c.add(List.copyOf(weaving.variants));
    if (!weaving.variants.isEmpty()) c.add(List.of());
    for (String v : WeaveOptions.variantNames(lib)) {
      if (!c.contains(List.of(v))) c.add(List.of(v));
    }
    return c;
  }

  /** The picture files a scene reads ({@code texture NAME = png PATH}). */
  private static List<Path> pictures(Scene scene) {
    List<Path> out = new ArrayList<>();
    for (Scene.TextureSpec t : scene.textures().values()) {
      if (t.kind() == TextureKind.PNG && t.argument() != null) {
        out.add(scene.directory().resolve(t.argument()));
      }
    }
    return out;
  }

  private static double[] numbers(String s) {
    String[] parts = s.trim().split(" +");
    double[] d = new double[parts.length];
    try {
      for (int i = 0; i < parts.length; i++) d[i] = Double.parseDouble(parts[i]);
    } catch (NumberFormatException e) {
      return new double[0];
    }
    return d;
  }

  private void startReadingCommands() {
    Thread t =
        new Thread(
            () -> {
              try (BufferedReader r =
                  new BufferedReader(new InputStreamReader(input, StandardCharsets.UTF_8))) {
                for (String l = r.readLine(); l != null; l = r.readLine()) commands.add(l);
              } catch (IOException e) {
                // Stdin closed or unreadable: the window's keys still work.
              }
            },
            "preview-stdin");
    t.setDaemon(true);
    t.start();
  }

  private static void deleteTree(Path root) throws IOException {
    if (!Files.exists(root)) return;
    try (Stream<Path> all = Files.walk(root)) {
      for (Path p : all.sorted(Comparator.reverseOrder()).toList()) Files.deleteIfExists(p);
    }
  }
}
