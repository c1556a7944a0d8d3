package org.shadeweaver.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.Callable;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Routine;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.emit.SourceMap;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.tree.ImportPolicy;
import org.shadeweaver.validate.GlslangValidator;
import picocli.CommandLine.Command;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.ParentCommand;
import picocli.CommandLine.TypeConversionException;

/** {@code weaver weave TREE}: writes the woven shader. */
@Command(
    name = "weave",
    mixinStandardHelpOptions = true,
    description = "Weave TREE into a fragment shader and print it (or write it with -o).")
final class WeaveCommand implements Callable<Integer> {
  @ParentCommand WeaverCommand parent;
  @Mixin Options options;
  @Mixin WeaveOptions weaving;

  @Parameters(paramLabel = "TREE", description = "The tree file.")
  Path tree;

  @Option(
      names = "--profile",
      paramLabel = "P",
      converter = ProfileConverter.class,
      description = "Target: glsl110 (the paper's dialect, default), glsl330 or vulkan.")
  Profile profile = Profile.GLSL110;

  @Option(
      names = {"-o", "--output"},
      paramLabel = "FILE",
      description = "Write the shader here.")
  Path output;

  @Option(names = "--validate", description = "Check the shader with glslangValidator.")
  boolean validate;

  @Option(
      names = "--interface",
      paramLabel = "FILE.json",
      description = "Write the shader's interface (uniforms, samplers, varyings) as JSON.")
  Path interfaceFile;

  @Option(
      names = "--vertex",
      paramLabel = "FILE",
      description = "Also weave the vertex stage that feeds the shader, and write it here.")
  Path vertexFile;

  @Option(
      names = "--vertex-interface",
      paramLabel = "FILE.json",
      description = "With --vertex: write the vertex stage's interface as JSON.")
  Path vertexInterfaceFile;

  /**
   * Loads, weaves, validates, then writes: every file first, each checked before any is written,
   * and the shader on stdout last, so a failing run prints nothing there and no input is ever
   * overwritten.
   */
  @Override
  public Integer call() {
    Report report = new Report(parent.err);
    List<Output> outputs = outputs();
    if (!distinct(outputs, report)) return report.finish();
    AtomLibrary library = options.load(report);
    if (library == null) return report.finish();
    if (!weaving.knownVariants(library, report)) return report.finish();
    Set<Path> read = new LinkedHashSet<>();
    read.add(tree);
    ImportPolicy searching = ImportPolicy.searching(weaving.includes);
    ImportPolicy recording =
        (importer, name) -> {
          ImportPolicy.Resolution r = searching.resolve(importer, name);
          if (r.file() != null) read.add(r.file());
          return r;
        };
    WeaveResult result =
        new Weaver(library)
            .weave(
                weaving
                    .apply(WeaveRequest.of(tree))
                    .withProfile(profile)
                    .withVertexStage(vertexFile != null)
                    .withImports(recording));
    report.add(result.diagnostics());
    if (!result.succeeded()) return report.finish();
    for (Atom a : library.atoms()) readFrom(a.position(), read);
    for (Routine r : library.routines()) readFrom(r.position(), read);
    if (!overwritesNoInput(outputs, read, report)) return report.finish();
    if (validate) {
      validate(result.glsl(), result.sourceMap(), Stage.FRAGMENT, report);
      if (result.vertex() != null) {
        validate(result.vertex().glsl(), result.vertex().sourceMap(), Stage.VERTEX, report);
      }
      if (report.hasErrors()) return report.finish();
    }
    Map<Path, String> texts = new LinkedHashMap<>();
    for (Output o : outputs) texts.put(o.path(), o.text(result));
    if (!FileOutputs.write(texts, report)) return report.finish();
    if (output == null) {
      parent.out.print(result.glsl());
      parent.out.flush();
    }
    return report.finish();
  }

  /** Adds the file of {@code at} to {@code read}, unless it is on the classpath. */
  private static void readFrom(Position at, Set<Path> read) {
    if (!at.path().startsWith("classpath:")) read.add(Path.of(at.path()));
  }

  /** One file the command writes, and what goes into it. */
  private record Output(
      String option, Path path, java.util.function.Function<WeaveResult, String> text) {
    String text(WeaveResult r) {
      return text.apply(r);
    }
  }

  private List<Output> outputs() {
    List<Output> out = new ArrayList<>();
    if (output != null) out.add(new Output("-o", output, WeaveResult::glsl));
    if (interfaceFile != null) {
      out.add(
          new Output("--interface", interfaceFile, r -> InterfaceJson.write(r.shaderInterface())));
    }
    if (vertexFile != null) out.add(new Output("--vertex", vertexFile, r -> r.vertex().glsl()));
    if (vertexInterfaceFile != null && vertexFile != null) {
      out.add(
          new Output(
              "--vertex-interface",
              vertexInterfaceFile,
              r -> InterfaceJson.write(r.vertex().shaderInterface())));
    }
    return out;
  }

  /** Two outputs into one file, or an output into the tree, are refused before anything is read. */
  private boolean distinct(List<Output> outputs, Report report) {
    Diagnostics d = new Diagnostics();
    for (int i = 0; i < outputs.size(); i++) {
      Output o = outputs.get(i);
      if (FileOutputs.same(o.path(), tree)) {
        d.error(
            DiagnosticCode.USAGE_OUTPUT_IS_INPUT,
            new Position(o.path().toString(), 0, 0),
            o.option() + " would overwrite the tree being woven");
      }
      for (Output before : outputs.subList(0, i)) {
        // Two outputs into one device (-o /dev/null --interface /dev/null) overwrite nothing.
        if (FileOutputs.same(o.path(), before.path()) && !FileOutputs.isDevice(o.path())) {
          d.error(
              DiagnosticCode.USAGE_SAME_OUTPUT,
              new Position(o.path().toString(), 0, 0),
              o.option() + " and " + before.option() + " name the same file");
        }
      }
    }
    report.add(d.list());
    return !d.hasErrors();
  }

  /** No output may replace a file the weave read: an imported tree, an atom file. */
  private boolean overwritesNoInput(List<Output> outputs, Set<Path> read, Report report) {
    Diagnostics d = new Diagnostics();
    for (Output o : outputs) {
      for (Path input : read) {
        if (FileOutputs.same(o.path(), input)) {
          d.error(
              DiagnosticCode.USAGE_OUTPUT_IS_INPUT,
              new Position(o.path().toString(), 0, 0),
              o.option() + " would overwrite " + input + ", which this weave reads");
          break;
        }
      }
    }
    report.add(d.list());
    return !d.hasErrors();
  }

  /**
   * Runs glslang on one woven stage. An error in a line copied from an atom body is the atom's (bad
   * input, at its file's line); one in the weaver's own lines is a weaver bug.
   */
  private void validate(String glsl, SourceMap map, Stage stage, Report report) {
    GlslangValidator.Result check = new GlslangValidator().validate(glsl, profile, stage);
    Diagnostics d = new Diagnostics();
    String stageName = stage.name().toLowerCase(java.util.Locale.ROOT);
    String which = "the woven " + stageName + " shader";
    List<Diagnostic> inBodies =
        check.status() == GlslangValidator.Status.REJECTED
            ? GlslangValidator.bodyErrors(
                glsl, check.output(), map, stageName + " shader for profile " + profile.name())
            : List.of();
    if (!inBodies.isEmpty()) {
      d.addAll(inBodies);
    } else if (check.status() == GlslangValidator.Status.TOOL_MISSING) {
      d.error(
          DiagnosticCode.VALIDATION_TOOL_MISSING,
          Position.synthetic("glslangValidator"),
          "cannot validate " + which + ": " + check.output());
    } else if (!check.accepted()) {
      String output =
          check.output().isEmpty() ? "(glslangValidator printed nothing)" : check.output();
      d.error(
          DiagnosticCode.VALIDATION_REJECTED,
          new Position(tree.toString(), 0, 0),
          "glslangValidator rejected "
              + which
              + " for profile "
              + profile.name()
              + ":\n    "
              + output.replace("\n", "\n    "));
    }
    report.add(d.list());
  }

  static final class ProfileConverter implements ITypeConverter<Profile> {
    @Override
    public Profile convert(String value) {
      Profile p = Profile.named(value);
      if (p == null) {
        throw new TypeConversionException(
            "unknown profile '" + value + "' (glsl110, glsl330, vulkan)");
      }
      return p;
    }
  }
}
