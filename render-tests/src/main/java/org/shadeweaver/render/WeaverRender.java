package org.shadeweaver.render;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;

/**
 * Runs the C harness {@code weaver-render} on Mesa's lavapipe: {@code VK_DRIVER_FILES} and {@code
 * VK_ICD_FILENAMES} are set to lavapipe's ICD file (both spellings, for old and new Vulkan loaders)
 * unless the caller's environment already sets them.
 */
public final class WeaverRender {
  /** Debian's lavapipe ICD file. */
  public static final String LAVAPIPE_ICD = "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json";

  /**
   * What a run printed and how it ended; {@code exitCode} -1 when it timed out.
   *
   * @param exitCode the harness's exit code ({@link HarnessInterface.ExitCode}), or -1
   * @param output its stdout and stderr together
   */
  public record Result(int exitCode, String output) {
    /** {@return whether the harness rendered and wrote the image} */
    public boolean ok() {
      return exitCode == HarnessInterface.ExitCode.OK.code();
    }
  }

  private final Path executable;

  /**
   * A runner of the harness binary at {@code executable}.
   *
   * @param executable the {@code weaver-render} binary
   */
  public WeaverRender(Path executable) {
    this.executable = executable;
  }

  /**
   * Runs with {@code arguments} (as {@link RenderInputs#arguments} makes them).
   *
   * @param arguments the harness's arguments
   * @param timeoutSeconds how long the run may take before it is killed
   * @return the exit code and the output
   * @throws IOException when the harness cannot be started
   */
  public Result run(List<String> arguments, long timeoutSeconds) throws IOException {
    List<String> command = new ArrayList<>();
    command.add(executable.toString());
    command.addAll(arguments);
    ProcessBuilder builder = new ProcessBuilder(command).redirectErrorStream(true);
    Map<String, String> env = builder.environment();
    String icd = env.getOrDefault("VK_DRIVER_FILES", env.get("VK_ICD_FILENAMES"));
    if (icd == null) icd = LAVAPIPE_ICD;
    env.putIfAbsent("VK_DRIVER_FILES", icd);
    env.putIfAbsent("VK_ICD_FILENAMES", icd);
    Path log = Files.createTempFile("weaver-render", ".log");
    try {
      builder.redirectOutput(log.toFile());
      Process process = builder.start();
      process.getOutputStream().close();
      boolean done;
      try {
        done = process.waitFor(timeoutSeconds, TimeUnit.SECONDS);
      } catch (InterruptedException e) {
        process.destroyForcibly();
        Thread.currentThread().interrupt();
        throw new IOException("interrupted while running " + executable);
      }
      if (!done) process.destroyForcibly();
      String output = Files.readString(log, StandardCharsets.UTF_8);
      return new Result(done ? process.exitValue() : -1, output);
    } finally {
      Files.deleteIfExists(log);
    }
  }
}
