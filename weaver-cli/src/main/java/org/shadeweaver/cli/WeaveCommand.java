package org.shadeweaver.cli;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Stage;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.search.SearchOrder;
import org.shadeweaver.validate.GlslangValidator;
import picocli.CommandLine.Command;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.ParentCommand;
import picocli.CommandLine.TypeConversionException;

/** {@code weaver weave TREE}: writes the woven shader. */
@Command(name = "weave", mixinStandardHelpOptions = true,
    description = "Weave TREE into a fragment shader and print it (or write it with -o).")
final class WeaveCommand implements Callable<Integer> {
  @ParentCommand WeaverCommand parent;
  @Mixin Options options;
  @Mixin SpaceOptions spaces;

  @Parameters(paramLabel = "TREE", description = "The tree file.")
  Path tree;

  @Option(names = "--profile", paramLabel = "P", converter = ProfileConverter.class,
      description = "Target: glsl110 (the paper's dialect, default), glsl330 or vulkan.")
  Profile profile = Profile.GLSL110;

  @Option(names = {"-o", "--output"}, paramLabel = "FILE", description = "Write the shader here.")
  Path output;

  @Option(names = "--validate", description = "Check the shader with glslangValidator.")
  boolean validate;

  @Option(names = "--coercion-order", paramLabel = "ORDER", converter = OrderConverter.class,
      description = "paper (fewest steps, then lowest cost; default) or cheapest (lowest cost, then fewest steps).")
  SearchOrder order = SearchOrder.PAPER;

  @Option(names = "--variant", paramLabel = "NAME",
      description = "Use the NAME variant of atoms where one exists (Atom@NAME), trading accuracy for"
          + " speed: unguarded (numerics without guards), per-vertex (view and light vectors per"
          + " vertex); repeatable, the first listed wins.")
  java.util.List<String> variants = new java.util.ArrayList<>();

  @Option(names = "--skip-renormalization",
      description = "Trust unit varyings as unit after interpolation instead of renormalizing them"
          + " per pixel (cheaper; interpolation shortens them between vertices).")
  boolean skipRenormalization;

  @Option(names = "--interface", paramLabel = "FILE.json",
      description = "Write the shader's interface (uniforms, samplers, varyings) as JSON.")
  Path interfaceFile;

  @Option(names = "--vertex", paramLabel = "FILE",
      description = "Also weave the vertex stage that feeds the shader, and write it here.")
  Path vertexFile;

  @Option(names = "--vertex-interface", paramLabel = "FILE.json",
      description = "With --vertex: write the vertex stage's interface as JSON.")
  Path vertexInterfaceFile;

  @Override
  public Integer call() {
    AtomLibrary library = options.loadOrReport(parent.err);
    if (library == null) return Main.BAD_INPUT;
    WeaveResult result = new Weaver(library)
        .weave(spaces.apply(WeaveRequest.of(tree)).withProfile(profile).withOrder(order)
            .withVertexStage(vertexFile != null).withVariants(variants)
            .withRenormalizedVaryings(!skipRenormalization));
    Options.print(result.diagnostics(), parent.err);
    if (!result.succeeded()) {
      Options.summary(result.diagnostics(), parent.err);
      return Main.BAD_INPUT;
    }
    if (validate) {
      int code = validate(result.glsl(), Stage.FRAGMENT);
      if (code == Main.OK && result.vertex() != null) code = validate(result.vertex().glsl(), Stage.VERTEX);
      if (code != Main.OK) return code;
    }
    try {
      if (output == null) {
        parent.out.print(result.glsl());
        parent.out.flush();
      } else {
        Files.writeString(output, result.glsl(), StandardCharsets.UTF_8);
      }
      if (interfaceFile != null) {
        Files.writeString(interfaceFile, result.shaderInterface().toJson(), StandardCharsets.UTF_8);
      }
      if (vertexFile != null) {
        Files.writeString(vertexFile, result.vertex().glsl(), StandardCharsets.UTF_8);
      }
      if (vertexInterfaceFile != null && result.vertex() != null) {
        Files.writeString(vertexInterfaceFile, result.vertex().shaderInterface().toJson(),
            StandardCharsets.UTF_8);
      }
    } catch (IOException e) {
      parent.err.println("weaver: error: cannot write: " + e.getMessage());
      return Main.BAD_INPUT;
    }
    return Main.OK;
  }

  private int validate(String glsl, Stage stage) {
    GlslangValidator.Result check = new GlslangValidator().validate(glsl, profile, stage);
    if (check.status() == GlslangValidator.Status.TOOL_MISSING) {
      parent.err.println("weaver: error: " + check.output());
      return Main.TOOL_MISSING;
    }
    if (!check.accepted()) {
      parent.err.println("internal error: glslangValidator rejected the woven " + stage.name().toLowerCase(java.util.Locale.ROOT)
          + " shader for profile " + profile.name() + "; this is a weaver bug, please report it with the tree:");
      parent.err.println(check.output().isEmpty() ? "(glslangValidator printed nothing)" : check.output());
      return Main.INTERNAL;
    }
    return Main.OK;
  }

  static final class ProfileConverter implements ITypeConverter<Profile> {
    @Override
    public Profile convert(String value) {
      Profile p = Profile.named(value);
      if (p == null) {
        throw new TypeConversionException("unknown profile '" + value + "' (glsl110, glsl330, vulkan)");
      }
      return p;
    }
  }

  static final class OrderConverter implements ITypeConverter<SearchOrder> {
    @Override
    public SearchOrder convert(String value) {
      SearchOrder o = SearchOrder.named(value);
      if (o == null) throw new TypeConversionException("unknown coercion order '" + value + "' (paper, cheapest)");
      return o;
    }
  }
}
