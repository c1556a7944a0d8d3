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
import org.shadeweaver.render.RenderInputs;
import org.shadeweaver.render.Scene;
import org.shadeweaver.render.SceneParser;
import org.shadeweaver.search.SearchOrder;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.Diagnostics;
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
    json.append("\n]}\n");
    Files.writeString(out.resolve("manifest.json"), json.toString());
  }

  /**
   * The weaves measured: the default ({@code paper}), and each speed-against-accuracy option of the
   * weaver alone, and all of them together ({@code fastest}).
   */
  static final List<String> CONFIGS =
      List.of("paper", "cheapest", "unguarded", "per-vertex", "skip-renormalization", "fastest");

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
