package org.shadeweaver.rendertests.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.render.HandWrittenStage;
import org.shadeweaver.render.RenderInputs;
import org.shadeweaver.render.Scene;
import org.shadeweaver.render.SceneParser;
import org.shadeweaver.render.SceneSpaces;
import org.shadeweaver.search.SearchOrder;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.space.SpaceModel;
import org.shadeweaver.validate.GlslangValidator;

/**
 * Prepares everything {@code scripts/bench-report} runs through the harness, for every example of
 * the gallery that has a tree, a hand-written {@code reference.frag} and a scene: the woven shaders
 * of both stages for Vulkan by default ({@code paper}) and with each speed-against-accuracy option
 * ({@link #CONFIGS}), the hand-written fragment shader, and a <em>constant</em> fragment shader
 * (the woven declarations, a body that writes one color) used as the baseline of the executed
 * instruction counts; the scene's inputs at the scene's size (timing) and at a small size
 * (instruction counting); and {@code manifest.json} with the harness arguments of each render.
 *
 * <p>Arguments: {@code OUT_DIR COUNT_SIZE}. Run from the repository root.
 */
public final class BenchInputs {
  /** The constant color the baseline shader writes: its pixels count the covered area. */
  static final String CONSTANT = "0.125, 0.25, 0.375, 1.0";

  private BenchInputs() {}

  public static void main(String[] args) throws IOException {
    Path out = Path.of(args.length > 0 ? args[0] : "target/bench-report/work");
    int countSize = args.length > 1 ? Integer.parseInt(args[1]) : 64;
    Files.createDirectories(out);
    Weaver weaver = new Weaver(AtomLibrary.standard().library());
    StringBuilder json =
        new StringBuilder("{\n\"constant\": [" + CONSTANT + "],\n\"examples\": [\n");
    boolean first = true;
    List<Path> dirs;
    try (Stream<Path> s = Files.list(Path.of("examples"))) {
      dirs = s.filter(Files::isDirectory).sorted().toList();
    }
    for (Path d : dirs) {
      String name = d.getFileName().toString();
      Path tree = d.resolve(name + ".tree");
      Path reference = d.resolve("reference.frag");
      Path scenePath = d.resolve("scene.scene");
      if (!Files.exists(tree) || !Files.exists(reference) || !Files.exists(scenePath)) continue;
      Path work = out.resolve(name);
      Files.createDirectories(work);
      StringBuilder e = new StringBuilder();
      e.append("{\"name\": ").append(q(name)).append(", \"dir\": ").append(q(work.toString()));
      boolean ok = true;
      for (String o : CONFIGS) {
        boolean paper = o.equals("paper");
        Diagnostics diagnostics = new Diagnostics();
        WeaveResult w =
            weaver.weave(
                configure(
                    o, WeaveRequest.of(tree).withProfile(Profile.VULKAN).withVertexStage(true)));
        if (!w.succeeded()) {
          System.err.println(
              name + " (" + o + "): " + w.diagnostics().stream().map(Diagnostic::format).toList());
          ok = false;
          break;
        }
        Files.writeString(work.resolve(o + ".frag"), w.glsl());
        Files.writeString(work.resolve(o + ".vert"), w.vertex().glsl());
        Path frag = compile(w.glsl(), Stage.FRAGMENT, work.resolve(o + ".frag.spv"));
        Path vert = compile(w.vertex().glsl(), Stage.VERTEX, work.resolve(o + ".vert.spv"));
        Scene scene = new SceneParser(diagnostics).read(scenePath);
        if (scene == null || diagnostics.hasErrors() || frag == null || vert == null) {
          System.err.println(
              name + ": " + diagnostics.list().stream().map(Diagnostic::format).toList());
          ok = false;
          break;
        }
        Scene small =
            scene.withSize(
                countSize,
                Math.max(1, (int) Math.round(countSize * (double) scene.height() / scene.width())));
        e.append(",\n  ").append(q(o)).append(": {");
        List<String> shaders = new ArrayList<>(List.of(o));
        if (paper) {
          // The hand-written shader has the woven (paper order) interface: same inputs.
          Files.copy(
              reference,
              work.resolve("reference.frag"),
              java.nio.file.StandardCopyOption.REPLACE_EXISTING);
          if (compile(
                  Files.readString(reference), Stage.FRAGMENT, work.resolve("reference.frag.spv"))
              == null) {
            ok = false;
            break;
          }
          String glsl = w.glsl();
          int main = glsl.indexOf("void main(void) {");
          String constant =
              glsl.substring(0, main)
                  + "void main(void) {\n    fragColor = vec4("
                  + CONSTANT
                  + ");\n}\n";
          Files.writeString(work.resolve("constant.frag"), constant);
          if (compile(constant, Stage.FRAGMENT, work.resolve("constant.frag.spv")) == null) {
            ok = false;
            break;
          }
          shaders.add("reference");
          shaders.add("constant");
        }
        boolean firstSize = true;
        for (Scene sc : paper ? List.of(scene, small) : List.of(scene)) {
          String size = sc == scene ? "time" : "count";
          Path inputs = work.resolve(o + "-" + size);
          Files.createDirectories(inputs);
          RenderInputs in =
              RenderInputs.prepare(
                  sc, w.vertex().shaderInterface(), w.shaderInterface(), inputs, diagnostics);
          if (in == null || diagnostics.hasErrors()) {
            System.err.println(
                name + ": " + diagnostics.list().stream().map(Diagnostic::format).toList());
            ok = false;
            break;
          }
          e.append(firstSize ? "" : ",")
              .append("\n    ")
              .append(q(size))
              .append(": {\"width\": ")
              .append(sc.width())
              .append(", \"height\": ")
              .append(sc.height());
          firstSize = false;
          for (String s : shaders) {
            List<String> a =
                in.arguments(vert, work.resolve(s + ".frag.spv"), inputs.resolve(s + ".img"));
            e.append(",\n      ").append(q(s)).append(": [");
            for (int i = 0; i < a.size(); i++) e.append(i == 0 ? "" : ", ").append(q(a.get(i)));
            e.append("]");
          }
          e.append("}");
        }
        if (!ok) break;
        e.append("}");
      }
      if (!ok) {
        System.exit(1);
      }
      e.append("}");
      json.append(first ? "" : ",\n").append(e);
      first = false;
      System.err.println("bench inputs: " + name);
    }
    json.append("\n],\n\"configs\": [");
    for (int i = 1; i < CONFIGS.size(); i++) {
      json.append(i == 1 ? "\n" : ",\n")
          .append("  {\"name\": ")
          .append(q(CONFIGS.get(i)))
          .append(", \"flags\": ")
          .append(q(FLAGS.get(CONFIGS.get(i))))
          .append("}");
    }
    json.append("\n],\n\"space_free\": [\n");
    String spaceFree = spaceFree(weaver, out.resolve("space-free"), countSize);
    if (spaceFree == null) System.exit(1);
    json.append(spaceFree).append("\n]}\n");
    Files.writeString(out.resolve("manifest.json"), json.toString());
  }

  /**
   * Issue 9's measurements, for every folder of {@code examples/space-free}: a tree with a scene
   * and an expert pair ({@code NAME.tree}, {@code scene.scene}, {@code expert.vert}, {@code
   * expert.frag}) is woven by default with the spaces its scene declares unitary, as {@code weaver
   * render} weaves it; its expert pair is rendered with its own vertex stage, bound by the same
   * scene; a constant shader with the woven declarations and vertex stage is the baseline and
   * calibration of the counts. A folder with a hand-written {@code naive.vert} + {@code naive.frag}
   * and a scene is measured against every woven example with the same scene (the same file
   * contents): the naive view-space bump mapping against bump-mapping. Returns the manifest's
   * entries, or null after reporting a problem.
   */
  static String spaceFree(Weaver weaver, Path out, int countSize) throws IOException {
    Path root = Path.of("examples", "space-free");
    if (!Files.isDirectory(root)) return "";
    List<Path> dirs;
    try (Stream<Path> s = Files.list(root)) {
      dirs = s.filter(Files::isDirectory).sorted().toList();
    }
    List<Path> naive = new ArrayList<>();
    for (Path d : dirs) {
      if (Files.exists(d.resolve("naive.vert"))
          && Files.exists(d.resolve("naive.frag"))
          && Files.exists(d.resolve("scene.scene"))) naive.add(d);
    }
    StringBuilder json = new StringBuilder();
    for (Path d : dirs) {
      String name = d.getFileName().toString();
      Path tree = d.resolve(name + ".tree");
      Path scenePath = d.resolve("scene.scene");
      if (!Files.exists(tree)
          || !Files.exists(scenePath)
          || !Files.exists(d.resolve("expert.vert"))
          || !Files.exists(d.resolve("expert.frag"))) continue;
      Path work = out.resolve(name);
      Files.createDirectories(work);
      Diagnostics diagnostics = new Diagnostics();
      Scene scene = new SceneParser(diagnostics).read(scenePath);
      SpaceModel spaces = scene == null ? null : SceneSpaces.declared(scene, null, diagnostics);
      if (spaces == null || diagnostics.hasErrors()) return failed(name, diagnostics.list());
      WeaveResult w =
          weaver.weave(
              WeaveRequest.of(tree)
                  .withProfile(Profile.VULKAN)
                  .withVertexStage(true)
                  .withSpaces(spaces));
      if (!w.succeeded()) return failed(name, w.diagnostics());
      Files.writeString(work.resolve("woven.frag"), w.glsl());
      Files.writeString(work.resolve("woven.vert"), w.vertex().glsl());
      Path frag = compile(w.glsl(), Stage.FRAGMENT, work.resolve("woven.frag.spv"));
      Path vert = compile(w.vertex().glsl(), Stage.VERTEX, work.resolve("woven.vert.spv"));
      String glsl = w.glsl();
      String constantGlsl =
          glsl.substring(0, glsl.indexOf("void main(void) {"))
              + "void main(void) {\n    fragColor = vec4("
              + CONSTANT
              + ");\n}\n";
      Files.writeString(work.resolve("constant.frag"), constantGlsl);
      Path constant = compile(constantGlsl, Stage.FRAGMENT, work.resolve("constant.frag.spv"));
      if (frag == null || vert == null || constant == null) return null;
      StringBuilder e = new StringBuilder();
      e.append("{\"name\": ").append(q(name)).append(", \"dir\": ").append(q(work.toString()));
      // The scene's size (the counts) and a smaller one (the calibration: which driver call sites
      // run the fragment shader).
      Scene small =
          scene.withSize(
              countSize,
              Math.max(1, (int) Math.round(countSize * (double) scene.height() / scene.width())));
      for (Scene sc : List.of(scene, small)) {
        String size = sc == scene ? "time" : "count";
        Path inputs = work.resolve(size);
        Files.createDirectories(inputs);
        RenderInputs in =
            RenderInputs.prepare(
                sc, w.vertex().shaderInterface(), w.shaderInterface(), inputs, diagnostics);
        if (in == null || diagnostics.hasErrors()) return failed(name, diagnostics.list());
        e.append(",\n  ").append(q(size)).append(": {\"width\": ").append(sc.width());
        e.append(", \"height\": ").append(sc.height());
        e.append(", \"constant\": ")
            .append(args(in.arguments(vert, constant, inputs.resolve("constant.img"))));
        if (sc != scene) {
          e.append("}");
          continue;
        }
        e.append(", \"woven\": ")
            .append(args(in.arguments(vert, frag, inputs.resolve("woven.img"))));
        String pair = pair(weaver, d, "expert", scene, inputs, diagnostics);
        if (pair == null) return failed(name, diagnostics.list());
        e.append(", \"expert\": ").append(pair);
        List<String> naiveNames = new ArrayList<>();
        for (Path n : naive) {
          if (!Files.readString(n.resolve("scene.scene")).equals(Files.readString(scenePath))) {
            continue;
          }
          Scene naiveScene = new SceneParser(diagnostics).read(n.resolve("scene.scene"));
          if (naiveScene == null) return failed(name, diagnostics.list());
          String np =
              pair(
                  weaver,
                  n,
                  "naive",
                  naiveScene,
                  inputs.resolve(n.getFileName().toString()),
                  diagnostics);
          if (np == null) return failed(n.getFileName().toString(), diagnostics.list());
          String key = "naive:" + n.getFileName();
          e.append(", ").append(q(key)).append(": ").append(np);
          naiveNames.add(n.getFileName().toString());
        }
        e.append(", \"naive\": [");
        for (int i = 0; i < naiveNames.size(); i++) {
          e.append(i == 0 ? "" : ", ").append(q(naiveNames.get(i)));
        }
        e.append("]}");
      }
      e.append("}");
      json.append(json.length() == 0 ? "" : ",\n").append(e);
      System.err.println("bench inputs: space-free/" + name);
    }
    return json.toString();
  }

  /**
   * The harness arguments of the hand-written pair {@code dir/PREFIX.vert} + {@code
   * dir/PREFIX.frag}, compiled and bound by {@code scene} (as {@code weaver render --reference
   * F.frag --reference-vertex F.vert} does) into {@code inputs/PREFIX}; null after reporting.
   */
  private static String pair(
      Weaver weaver, Path dir, String prefix, Scene scene, Path inputs, Diagnostics diagnostics)
      throws IOException {
    HandWrittenStage v =
        HandWrittenStage.compile(
            dir.resolve(prefix + ".vert"), Stage.VERTEX, weaver.library(), diagnostics);
    HandWrittenStage f =
        HandWrittenStage.compile(
            dir.resolve(prefix + ".frag"), Stage.FRAGMENT, weaver.library(), diagnostics);
    if (v == null || f == null || !HandWrittenStage.checkLinked(v, f, diagnostics)) return null;
    Path into = inputs.resolve(prefix);
    Files.createDirectories(into);
    RenderInputs in =
        RenderInputs.prepare(scene, v.shaderInterface(), f.shaderInterface(), into, diagnostics);
    if (in == null || diagnostics.hasErrors()) return null;
    Path vert = Files.write(into.resolve(prefix + ".vert.spv"), v.spirv());
    Path frag = Files.write(into.resolve(prefix + ".frag.spv"), f.spirv());
    return args(in.arguments(vert, frag, into.resolve(prefix + ".img")));
  }

  private static String failed(String name, List<Diagnostic> diagnostics) {
    System.err.println(
        "space-free/" + name + ": " + diagnostics.stream().map(Diagnostic::format).toList());
    return null;
  }

  private static String args(List<String> a) {
    StringBuilder b = new StringBuilder("[");
    for (int i = 0; i < a.size(); i++) b.append(i == 0 ? "" : ", ").append(q(a.get(i)));
    return b.append("]").toString();
  }

  /**
   * The weaves measured: the default ({@code paper}), and each speed-against-accuracy option of the
   * weaver alone, and all of them together ({@code fastest}).
   */
  static final List<String> CONFIGS =
      List.of("paper", "cheapest", "unguarded", "per-vertex", "skip-renormalization", "fastest");

  /**
   * The command-line flags of {@code weaver weave} (the CLI's {@code WeaveOptions}) that make the
   * same request as {@link #configure} does for each configuration; the manifest carries them, so
   * that the report names each configuration by the flags a user types.
   */
  static final java.util.Map<String, String> FLAGS =
      java.util.Map.of(
          "cheapest", "--coercion-order cheapest",
          "unguarded", "--variant unguarded",
          "per-vertex", "--variant per-vertex",
          "skip-renormalization", "--skip-renormalization",
          "fastest",
              "--coercion-order cheapest --variant unguarded --variant per-vertex"
                  + " --skip-renormalization");

  static WeaveRequest configure(String config, WeaveRequest r) {
    switch (config) {
      case "paper":
        return r;
      case "cheapest":
        return r.withOrder(SearchOrder.CHEAPEST);
      case "unguarded":
        return r.withVariants(List.of("unguarded"));
      case "per-vertex":
        return r.withVariants(List.of("per-vertex"));
      case "skip-renormalization":
        return r.withRenormalizedVaryings(false);
      case "fastest":
        return r.withOrder(SearchOrder.CHEAPEST)
            .withVariants(List.of("unguarded", "per-vertex"))
            .withRenormalizedVaryings(false);
      default:
        throw new IllegalArgumentException(config);
    }
  }

  private static Path compile(String glsl, Stage stage, Path file) throws IOException {
    GlslangValidator.Result r = new GlslangValidator().validate(glsl, Profile.VULKAN, stage);
    if (!r.accepted() || r.spirv() == null) {
      System.err.println(
          file
              + ": glslang rejected the "
              + stage.name().toLowerCase(Locale.ROOT)
              + " stage: "
              + r.output());
      return null;
    }
    Files.write(file, r.spirv());
    return file;
  }

  private static String q(String s) {
    StringBuilder b = new StringBuilder("\"");
    for (char c : s.toCharArray()) {
      if (c == '"' || c == '\\') b.append('\\');
      b.append(c);
    }
    return b.append('"').toString();
  }
}
