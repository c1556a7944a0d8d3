package org.shadeweaver.cli;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

/**
 * A CLI transcript file: the arguments, optional system properties, the exit code, and stdout and
 * stderr in full.
 *
 * <pre>
 * args: weave ../examples/bumpy-glass/bumpy-glass.tree --profile vulkan
 * property: weaver.glslang=/bin/false
 * exit: 0
 * --- stdout
 * ...
 * --- stderr
 * ...
 * </pre>
 */
record Transcript(
    List<String> args, Map<String, String> properties, int exit, String stdout, String stderr) {

  static Transcript read(Path file) throws IOException {
    List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
    List<String> args = new ArrayList<>();
    java.util.LinkedHashMap<String, String> props = new java.util.LinkedHashMap<>();
    int exit = -1;
    int i = 0;
    for (; i < lines.size() && !lines.get(i).equals("--- stdout"); i++) {
      String l = lines.get(i);
      if (l.startsWith("args: ")) {
        String words = l.substring(6).trim();
        if (!words.isEmpty()) args.addAll(List.of(words.split("\\s+")));
      } else if (l.startsWith("property: ")) {
        String[] kv = l.substring(10).split("=", 2);
        props.put(kv[0], kv[1]);
      } else if (l.startsWith("exit: ")) {
        exit = Integer.parseInt(l.substring(6).trim());
      }
    }
    StringBuilder out = new StringBuilder();
    StringBuilder err = new StringBuilder();
    StringBuilder into = out;
    for (i++; i < lines.size(); i++) {
      if (lines.get(i).equals("--- stderr")) {
        into = err;
        continue;
      }
      into.append(lines.get(i)).append('\n');
    }
    return new Transcript(args, props, exit, out.toString(), err.toString());
  }

  /** Runs the arguments in-process and records what happened. */
  Transcript run() {
    ByteArrayOutputStream out = new ByteArrayOutputStream();
    ByteArrayOutputStream err = new ByteArrayOutputStream();
    Map<String, String> saved = new java.util.HashMap<>();
    properties.forEach(
        (k, v) -> {
          saved.put(k, System.getProperty(k));
          System.setProperty(k, v);
        });
    int code;
    try {
      code =
          Main.run(
              args.toArray(String[]::new),
              new PrintStream(out, true, StandardCharsets.UTF_8),
              new PrintStream(err, true, StandardCharsets.UTF_8));
    } finally {
      saved.forEach(
          (k, v) -> {
            if (v == null) System.clearProperty(k);
            else System.setProperty(k, v);
          });
    }
    return new Transcript(
        args,
        properties,
        code,
        out.toString(StandardCharsets.UTF_8),
        err.toString(StandardCharsets.UTF_8));
  }

  String format() {
    StringBuilder s = new StringBuilder("args: ").append(String.join(" ", args)).append('\n');
    properties.forEach(
        (k, v) -> s.append("property: ").append(k).append('=').append(v).append('\n'));
    s.append("exit: ").append(exit).append('\n').append("--- stdout\n").append(stdout);
    if (!stdout.isEmpty() && !stdout.endsWith("\n")) s.append('\n');
    s.append("--- stderr\n").append(stderr);
    if (!stderr.isEmpty() && !stderr.endsWith("\n")) s.append('\n');
    return s.toString();
  }
}
