package org.shadeweaver.examples;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The interface a SPIR-V module declares but never reads: stage inputs, uniform-block members and
 * samplers that no instruction uses (reflection by {@code spirv-dis}, from spirv-tools). A block
 * member counts as read when an access chain into the block names its index.
 */
final class SpirvLiveness {
  private static final Pattern VARIABLE =
      Pattern.compile("^\\s*%(\\d+) = OpVariable %(\\d+) (Input|Uniform|UniformConstant)\\b");
  private static final Pattern NAME = Pattern.compile("^\\s*OpName %(\\d+) \"([^\"]*)\"");
  private static final Pattern MEMBER =
      Pattern.compile("^\\s*OpMemberName %(\\d+) (\\d+) \"([^\"]*)\"");
  private static final Pattern POINTER =
      Pattern.compile("^\\s*%(\\d+) = OpTypePointer \\w+ %(\\d+)");
  private static final Pattern STRUCT = Pattern.compile("^\\s*%(\\d+) = OpTypeStruct\\b");
  private static final Pattern CONSTANT =
      Pattern.compile("^\\s*%(\\d+) = OpConstant %\\d+ (-?\\d+)$");
  private static final Pattern CHAIN = Pattern.compile("OpAccessChain %\\d+ %(\\d+) %(\\d+)");
  private static final Pattern ID = Pattern.compile("%(\\d+)");

  private SpirvLiveness() {}

  /** Names of the declared but unread inputs, block members and samplers. */
  static List<String> unread(byte[] spirv) throws IOException {
    Path file = Files.createTempFile("weaver", ".spv");
    try {
      Files.write(file, spirv);
      Process p =
          new ProcessBuilder("spirv-dis", "--raw-id", file.toString())
              .redirectErrorStream(true)
              .start();
      String text = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
      try {
        if (!p.waitFor(60, TimeUnit.SECONDS) || p.exitValue() != 0)
          throw new IOException("spirv-dis failed: " + text);
      } catch (InterruptedException e) {
        Thread.currentThread().interrupt();
        throw new IOException(e);
      }
      return unread(text.split("\n"));
    } finally {
      Files.deleteIfExists(file);
    }
  }

  static List<String> unread(String[] lines) {
    Map<String, String> names = new HashMap<>();
    Map<String, Map<Integer, String>> members = new HashMap<>();
    Map<String, String> pointee = new HashMap<>();
    Set<String> structs = new HashSet<>();
    Map<String, String> constants = new HashMap<>();
    Map<String, String> variables = new java.util.LinkedHashMap<>();
    for (String l : lines) {
      Matcher m;
      if ((m = NAME.matcher(l)).find()) names.put(m.group(1), m.group(2));
      if ((m = MEMBER.matcher(l)).find()) {
        members
            .computeIfAbsent(m.group(1), k -> new HashMap<>())
            .put(Integer.parseInt(m.group(2)), m.group(3));
      }
      if ((m = POINTER.matcher(l)).find()) pointee.put(m.group(1), m.group(2));
      if ((m = STRUCT.matcher(l)).find()) structs.add(m.group(1));
      if ((m = CONSTANT.matcher(l)).find()) constants.put(m.group(1), m.group(2));
      if ((m = VARIABLE.matcher(l)).find()) variables.put(m.group(1), pointee.get(m.group(2)));
    }
    Set<String> used = new HashSet<>();
    Map<String, Set<Integer>> usedMembers = new HashMap<>();
    for (String l : lines) {
      String t = l.strip();
      if (t.startsWith("OpName")
          || t.startsWith("OpMemberName")
          || t.startsWith("OpDecorate")
          || t.startsWith("OpMemberDecorate")
          || t.startsWith("OpEntryPoint")
          || t.contains("OpVariable")) {
        continue;
      }
      Matcher chain = CHAIN.matcher(t);
      if (chain.find() && constants.containsKey(chain.group(2))) {
        usedMembers
            .computeIfAbsent(chain.group(1), k -> new HashSet<>())
            .add(Integer.parseInt(constants.get(chain.group(2))));
      }
      Matcher ids = ID.matcher(t);
      while (ids.find()) used.add(ids.group(1));
    }
    Set<String> out = new LinkedHashSet<>();
    for (Map.Entry<String, String> v : variables.entrySet()) {
      String var = v.getKey();
      String type = v.getValue();
      if (type != null && structs.contains(type) && members.containsKey(type)) {
        Set<Integer> read = usedMembers.getOrDefault(var, Set.of());
        for (Map.Entry<Integer, String> member : members.get(type).entrySet()) {
          if (!read.contains(member.getKey())) out.add(member.getValue());
        }
      } else if (!used.contains(var)) {
        String name = names.getOrDefault(var, "%" + var);
        if (!name.startsWith("gl_")) out.add(name);
      }
    }
    return new ArrayList<>(out);
  }
}
