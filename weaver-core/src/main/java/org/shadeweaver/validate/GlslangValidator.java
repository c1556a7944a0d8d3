package org.shadeweaver.validate;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.shadeweaver.emit.Profile;

/**
 * Runs Khronos glslangValidator (Debian package glslang-tools) over woven GLSL: {@code -S frag} for
 * the GLSL profiles, {@code -V -S frag} for Vulkan, which also makes SPIR-V. The weaver promises
 * legal code, so a rejection is a weaver bug, not a user error.
 */
public final class GlslangValidator {
  /**
   * The outcome of one run.
   *
   * @param status accepted, rejected, or the tool missing
   * @param output what glslang printed, which says why it rejected the code
   * @param spirv the SPIR-V glslang made, when asked for and accepted; else null
   */
  public record Result(Status status, String output, byte[] spirv) {
    /** {@return whether glslang accepted the code} */
    public boolean accepted() {
      return status == Status.ACCEPTED;
    }
  }

  /** Accepted, rejected, or the tool could not be run. */
  public enum Status {
    /** glslang compiled the code. */
    ACCEPTED,
    /** glslang rejected the code; the output says why. */
    REJECTED,
    /** glslang could not be run. */
    TOOL_MISSING
  }

  private final String executable;

  /**
   * The validator on the PATH, or the one named by the system property {@code weaver.glslang} or
   * the environment variable {@code GLSLANG_VALIDATOR}.
   */
  public GlslangValidator() {
    this(
        System.getProperty(
            "weaver.glslang",
            System.getenv().getOrDefault("GLSLANG_VALIDATOR", "glslangValidator")));
  }

  /**
   * A validator that runs {@code executable}, a path or a name on the {@code PATH}.
   *
   * @param executable glslangValidator's path or name
   */
  public GlslangValidator(String executable) {
    this.executable = executable;
  }

  /**
   * Validates fragment-stage {@code glsl} for {@code profile}.
   *
   * @param glsl the shader's text
   * @param profile the target dialect
   * @return the outcome
   */
  public Result validate(String glsl, Profile profile) {
    return validate(glsl, profile, org.shadeweaver.atoms.Stage.FRAGMENT);
  }

  /**
   * Validates {@code glsl} of the given stage for {@code profile}.
   *
   * @param glsl the shader's text
   * @param profile the target dialect
   * @param stage the stage the text is
   * @return the outcome
   */
  public Result validate(String glsl, Profile profile, org.shadeweaver.atoms.Stage stage) {
    return validate(glsl, profile.validatorArguments(stage), profile.usesBlocks());
  }

  /**
   * Compiles Vulkan GLSL of the given stage and returns glslang's reflection of what it reads, or
   * null when it does not compile (the result's output says why).
   *
   * @param glsl the shader's text, a Vulkan profile's
   * @param stage the stage the text is
   * @return the reflection, or null
   */
  public Reflection reflect(String glsl, org.shadeweaver.atoms.Stage stage) {
    String s = stage == org.shadeweaver.atoms.Stage.VERTEX ? "vert" : "frag";
    Result r = validate(glsl, java.util.List.of("-V", "-l", "-q", "-S", s), true);
    return r.accepted() ? Reflection.parse(r.output()) : null;
  }

  /**
   * Validates {@code glsl} with explicit arguments before the file name (such as {@code -S vert});
   * with {@code spirv}, also returns the SPIR-V glslang made.
   *
   * @param glsl the shader's text
   * @param arguments glslang's arguments before the file name
   * @param spirv whether to return the SPIR-V
   * @return the outcome
   */
  public Result validate(String glsl, List<String> arguments, boolean spirv) {
    Path dir = null;
    try {
      dir = Files.createTempDirectory("weaver-glslang");
      Path source = dir.resolve("woven.glsl");
      Files.writeString(source, glsl, StandardCharsets.UTF_8);
      List<String> command = new ArrayList<>();
      command.add(executable);
      command.addAll(arguments);
      Path out = dir.resolve("woven.spv");
      if (spirv) {
        command.add("-o");
        command.add(out.toString());
      }
      command.add(source.toString());
      Process process;
      try {
        process = new ProcessBuilder(command).redirectErrorStream(true).start();
      } catch (IOException e) {
        return new Result(
            Status.TOOL_MISSING,
            "cannot run '"
                + executable
                + "': "
                + e.getMessage()
                + " (install the Debian package glslang-tools)",
            null);
      }
      process.getOutputStream().close();
      String output = new String(process.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
      if (!process.waitFor(60, TimeUnit.SECONDS)) {
        process.destroyForcibly();
        return new Result(Status.REJECTED, "glslangValidator timed out", null);
      }
      output = output.replace(source.toString(), "woven.glsl").strip();
      if (process.exitValue() != 0) return new Result(Status.REJECTED, output, null);
      byte[] code = spirv && Files.exists(out) ? Files.readAllBytes(out) : null;
      return new Result(Status.ACCEPTED, output, code);
    } catch (IOException e) {
      return new Result(
          Status.TOOL_MISSING, "cannot run '" + executable + "': " + e.getMessage(), null);
    } catch (InterruptedException e) {
      Thread.currentThread().interrupt();
      return new Result(Status.REJECTED, "interrupted", null);
    } finally {
      if (dir != null) deleteQuietly(dir);
    }
  }

  private static void deleteQuietly(Path dir) {
    try (Stream<Path> walk = Files.walk(dir)) {
      for (Path p : walk.sorted(Comparator.reverseOrder()).toList()) Files.deleteIfExists(p);
    } catch (IOException ignored) {
      // A leftover temporary file is harmless.
    }
  }
}
