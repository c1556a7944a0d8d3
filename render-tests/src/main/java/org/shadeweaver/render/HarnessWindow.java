package org.shadeweaver.render;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;

/**
 * The harness's window for the live preview, {@code weaver-render --window --control}: started with
 * one set of inputs, then told to load others, to capture the presented picture or to quit, by
 * lines on its stdin; its acknowledgements and the user's mouse and keys arrive, in order, as
 * {@link Event}s. The lines are {@link HarnessInterface.Control}'s. The window runs on Mesa's
 * lavapipe unless the environment names another driver, and on the X display of {@code DISPLAY}.
 */
public final class HarnessWindow implements AutoCloseable {
  /** One line the harness printed: an acknowledgement or an input event, and its arguments. */
  public record Event(HarnessInterface.Control kind, String arguments) {}

  private final Process process;
  private final Writer commands;
  private final BlockingQueue<Event> events = new LinkedBlockingQueue<>();
  private final StringBuffer output = new StringBuffer();
  private final Thread stdoutReader;
  private final Thread stderrReader;

  private HarnessWindow(Process process) {
    this.process = process;
    this.commands = new OutputStreamWriter(process.getOutputStream(), StandardCharsets.UTF_8);
    this.stdoutReader = reader(process.getInputStream(), true);
    this.stderrReader = reader(process.getErrorStream(), false);
  }

  /**
   * Opens the window on the inputs of {@code arguments} (as {@link RenderInputs#arguments} makes
   * them); the first {@link HarnessInterface.Control#LOADED} event says they are shown.
   *
   * @param harness the harness executable
   * @param arguments the harness's input arguments
   * @return the open window
   * @throws IOException when the harness cannot be started
   */
  public static HarnessWindow open(Path harness, List<String> arguments) throws IOException {
    List<String> command = new ArrayList<>();
    command.add(harness.toString());
    command.addAll(arguments);
    command.add("--window");
    command.add("--control");
    ProcessBuilder builder = new ProcessBuilder(command);
    Map<String, String> env = builder.environment();
    String icd = env.getOrDefault("VK_DRIVER_FILES", env.get("VK_ICD_FILENAMES"));
    if (icd == null) icd = WeaverRender.LAVAPIPE_ICD;
    env.putIfAbsent("VK_DRIVER_FILES", icd);
    env.putIfAbsent("VK_ICD_FILENAMES", icd);
    return new HarnessWindow(builder.start());
  }

  private Thread reader(InputStream stream, boolean protocol) {
    Thread t =
        new Thread(
            () -> {
              try (BufferedReader r =
                  new BufferedReader(new InputStreamReader(stream, StandardCharsets.UTF_8))) {
                for (String line = r.readLine(); line != null; line = r.readLine()) {
                  Event e = protocol ? parse(line) : null;
                  if (e != null) events.add(e);
                  else output.append(line).append('\n');
                }
              } catch (IOException e) {
                output.append("(reading the harness: ").append(e.getMessage()).append(")\n");
              }
            },
            protocol ? "harness-stdout" : "harness-stderr");
    t.setDaemon(true);
    t.start();
    return t;
  }

  /** The event a stdout line is, or null for the harness's other lines (device, ...). */
  static Event parse(String line) {
    for (HarnessInterface.Control c : HarnessInterface.Control.values()) {
      String args = c.command() ? null : c.argumentsOf(line);
      if (args != null) return new Event(c, args);
    }
    return null;
  }

  /**
   * Replaces every input with {@code arguments}: written to {@code argumentsFile} (one a line,
   * renamed into place so the harness never reads half a file) and loaded; a {@link
   * HarnessInterface.Control#LOADED} event naming the file follows once they are shown.
   *
   * @param arguments the harness's new input arguments
   * @param argumentsFile where to write them
   * @throws IOException when the file cannot be written or the harness has ended
   */
  public void load(List<String> arguments, Path argumentsFile) throws IOException {
    StringBuilder text = new StringBuilder();
    for (String a : arguments) {
      if (a.indexOf('\n') >= 0 || a.indexOf('\r') >= 0) {
        throw new IOException("a harness argument holds a line break: " + a);
      }
      text.append(a).append('\n');
    }
    Path partial = argumentsFile.resolveSibling(argumentsFile.getFileName() + ".partial");
    Files.writeString(partial, text, StandardCharsets.UTF_8);
    Files.move(
        partial,
        argumentsFile,
        StandardCopyOption.REPLACE_EXISTING,
        StandardCopyOption.ATOMIC_MOVE);
    send(HarnessInterface.Control.LOAD.line(argumentsFile.toString()));
  }

  /**
   * Asks for the next presented picture in {@code image} (an image file of the displayed 8-bit
   * values, see {@link HarnessInterface.Control#CAPTURED}); the event follows once it is written.
   *
   * @param image the file to write
   * @throws IOException when the harness has ended
   */
  public void capture(Path image) throws IOException {
    send(HarnessInterface.Control.CAPTURE.line(image.toString()));
  }

  private void send(String line) throws IOException {
    if (line.length() + 1 > HarnessInterface.Control.LINE_MAX) {
      throw new IOException(
          "a harness command over " + HarnessInterface.Control.LINE_MAX + " bytes");
    }
    commands.write(line + "\n");
    commands.flush();
  }

  /**
   * The next event, waiting up to {@code millis}.
   *
   * @param millis how long to wait
   * @return the event, or null when none came (or the harness ended)
   * @throws InterruptedException when the wait is interrupted
   */
  public Event poll(long millis) throws InterruptedException {
    return events.poll(millis, TimeUnit.MILLISECONDS);
  }

  /**
   * Whether the harness still runs.
   *
   * @return true while its process is alive
   */
  public boolean alive() {
    return process.isAlive();
  }

  /**
   * The harness's exit code, once it ended.
   *
   * @return the exit code
   */
  public int exitCode() {
    return process.exitValue();
  }

  /**
   * What the harness printed besides events: its device lines and any error.
   *
   * @return the text so far
   * @throws InterruptedException when waiting for its readers is interrupted
   */
  public String output() throws InterruptedException {
    if (!process.isAlive()) {
      stdoutReader.join(2000);
      stderrReader.join(2000);
    }
    return output.toString();
  }

  /** Asks the harness to quit, and ends it if it has not within ten seconds. */
  @Override
  public void close() throws IOException {
    try {
      if (process.isAlive()) send(HarnessInterface.Control.QUIT.line());
    } catch (IOException e) {
      // Its stdin is already closed: it is ending anyway.
    }
    try {
      if (!process.waitFor(10, TimeUnit.SECONDS)) process.destroyForcibly().waitFor();
    } catch (InterruptedException e) {
      process.destroyForcibly();
      Thread.currentThread().interrupt();
    }
  }
}
