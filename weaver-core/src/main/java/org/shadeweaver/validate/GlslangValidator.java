package org.shadeweaver.validate;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.emit.SourceMap;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.Severity;
import org.shadeweaver.source.SourceLine;

/**
 * Runs Khronos glslangValidator (Debian package glslang-tools) over woven GLSL: {@code -S frag} for
 * the GLSL profiles, {@code -V -S frag} for Vulkan, which also makes SPIR-V. The weaver promises
 * legal code for the lines it writes, so a rejection there is a weaver bug; an error in a line
 * copied from an atom body is the atom's, and {@link #bodyErrors} reports it at the atom file.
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

  /** One error line of glslang: {@code ERROR: 0:12: 'foo' : undeclared identifier}. */
  private static final Pattern ERROR =
      Pattern.compile("^ERROR: [^:\\n]*:(\\d+): (.*)$", Pattern.MULTILINE);

  private static final Pattern QUOTED = Pattern.compile("^'([^']*)' *:");

  /** A glslang message quoted in a diagnostic is cut here (it may quote a long identifier). */
  private static final int MAX_MESSAGE = 300;

  /**
   * glslang's errors in lines that {@code glsl} copied from atom bodies, as bad-input diagnostics
   * ({@code A020}) at the atom file's line, quoting it; empty when glslang's first error is in a
   * line the weaver wrote (or copied from its own standard library), which makes the woven output
   * itself wrong (an internal error, for the caller to report). Errors after the first on the
   * weaver's lines are counted, not reported: a broken body makes later lines fail too. A syntax
   * error at the start of the weaver's line after a body (a body's last statement without its
   * semicolon) is the body's, at its end.
   *
   * @param glsl the woven shader glslang read
   * @param output glslang's messages
   * @param map where the shader's body lines came from
   * @param which the shader, for the message: {@code fragment shader for profile glsl330}
   * @return the errors in body lines, or empty when the first error is the weaver's
   */
  public static List<Diagnostic> bodyErrors(
      String glsl, String output, SourceMap map, String which) {
    List<Diagnostic> out = new ArrayList<>();
    if (map == null || map.spans().isEmpty()) return out;
    List<String> woven = glsl.lines().toList();
    int unmapped = 0;
    Matcher m = ERROR.matcher(output);
    while (m.find()) {
      int line = Integer.parseInt(m.group(1));
      String message = m.group(2).strip();
      if (message.endsWith("compilation terminated")) continue;
      SourceLine origin = userLine(map, line);
      int column = 0;
      if (origin == null && message.contains("syntax error")) {
        origin = bodyLineBefore(woven, line, map);
        if (origin != null) column = origin.text().stripTrailing().length() + 1;
      }
      if (origin == null) {
        if (out.isEmpty()) return out;
        unmapped++;
        continue;
      }
      if (column == 0) column = columnOf(message, origin.text());
      Position at = new Position(origin.position().path(), origin.position().line(), column);
      out.add(
          new Diagnostic(
              Severity.ERROR,
              DiagnosticCode.ATOM_BODY_REJECTED,
              at,
              "glslang rejects this line of an atom body: "
                  + shortened(message)
                  + " (line "
                  + line
                  + " of the woven "
                  + which
                  + ")",
              origin.text()));
    }
    if (unmapped > 0 && !out.isEmpty()) {
      Diagnostic first = out.get(0);
      out.set(
          0,
          new Diagnostic(
              first.severity(),
              first.code(),
              first.position(),
              first.message()
                  + "; glslang reported "
                  + unmapped
                  + " more error"
                  + (unmapped == 1 ? "" : "s")
                  + " after it in the weaver's own lines, most likely caused by this one",
              first.sourceLine()));
    }
    return out;
  }

  /**
   * The body line just before woven line {@code line}, over blank and comment lines the weaver
   * wrote: where the statement that a syntax error at {@code line} interrupted began. Null when the
   * weaver's own code comes first.
   */
  private static SourceLine bodyLineBefore(List<String> woven, int line, SourceMap map) {
    for (int l = line - 1; l >= 1 && l <= woven.size(); l--) {
      SourceLine origin = userLine(map, l);
      String text = woven.get(l - 1).strip();
      if (origin != null && !text.isEmpty()) return origin;
      if (origin == null && !text.isEmpty() && !text.startsWith("//")) return null;
    }
    return null;
  }

  /**
   * The file line woven line {@code line} was copied from, unless it is the weaver's own: the
   * standard library ships with the weaver, so an error in its bodies is the weaver's bug.
   */
  private static SourceLine userLine(SourceMap map, int line) {
    SourceLine origin = map.origin(line);
    return origin == null || origin.position().path().startsWith("classpath:") ? null : origin;
  }

  /** The column of the token glslang quotes, when the line has it as a word; else the text's. */
  private static int columnOf(String message, String text) {
    Matcher q = QUOTED.matcher(message);
    if (q.find() && !q.group(1).isEmpty()) {
      Matcher w = Pattern.compile("\\b" + Pattern.quote(q.group(1)) + "\\b").matcher(text);
      if (w.find()) return w.start() + 1;
      int i = text.indexOf(q.group(1));
      if (i >= 0) return i + 1;
    }
    return text.length() - text.stripLeading().length() + 1;
  }

  /** glslang's message without its empty token quote and doubled blanks, and cut when long. */
  private static String shortened(String message) {
    String m = message.startsWith("'' :") ? message.substring(4) : message;
    m = m.replaceAll("\\s+", " ").strip();
    return m.length() <= MAX_MESSAGE ? m : m.substring(0, MAX_MESSAGE) + "...";
  }

  private static void deleteQuietly(Path dir) {
    try (Stream<Path> walk = Files.walk(dir)) {
      for (Path p : walk.sorted(Comparator.reverseOrder()).toList()) Files.deleteIfExists(p);
    } catch (IOException ignored) {
      // A leftover temporary file is harmless.
    }
  }
}
