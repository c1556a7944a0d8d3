package org.shadeweaver.validate;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * What glslang's reflection ({@code glslangValidator -V -l -q}) says a compiled shader reads: its
 * live uniforms and samplers with their std140 offsets, GL type codes and bindings. glslang only
 * reflects what the code uses, so a declared but unread uniform is missing here.
 *
 * @param uniforms name to entry, in glslang's order
 */
public record Reflection(Map<String, Entry> uniforms) {
  /**
   * One reflected uniform: std140 offset (-1 for samplers), GL type code, binding (-1 for block
   * members).
   *
   * @param name the uniform's name, without its block
   * @param offset std140 offset, -1 for samplers
   * @param type the GL type code glslang prints, such as {@code 8b51}
   * @param binding the binding, -1 for block members
   */
  public record Entry(String name, int offset, String type, int binding) {}

  private static final Pattern LINE =
      Pattern.compile(
          "^(\\w+): offset (-?\\d+), type (\\w+), size \\d+, index -?\\d+, binding (-?\\d+)");

  /**
   * Parses the "Uniform reflection:" section of glslang's output.
   *
   * @param output glslangValidator's output
   * @return the reflection
   */
  public static Reflection parse(String output) {
    Map<String, Entry> uniforms = new LinkedHashMap<>();
    boolean inUniforms = false;
    for (String line : output.split("\n")) {
      String l = line.strip();
      if (l.endsWith("reflection:")) {
        inUniforms = l.equals("Uniform reflection:");
        continue;
      }
      if (!inUniforms) continue;
      Matcher m = LINE.matcher(l);
      if (m.find()) {
        uniforms.put(
            m.group(1),
            new Entry(
                m.group(1),
                Integer.parseInt(m.group(2)),
                m.group(3),
                Integer.parseInt(m.group(4))));
      }
    }
    return new Reflection(Map.copyOf(uniforms));
  }
}
