package org.shadeweaver.render;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The stage inputs and outputs of a SPIR-V module with their locations, read from the binary
 * (SPIR-V 1.x specification, section 2.3: a five-word header, then instructions whose first word
 * holds the word count in its high half and the opcode in its low half). glslang's reflection lists
 * pipeline inputs without their locations, and the harness and the other stage match them by
 * location, so they are read here. Built-ins ({@code gl_Position}, {@code gl_FragCoord}, the {@code
 * gl_PerVertex} block) are left out. Also says whether a uniform block member is {@code row_major},
 * which the renderer's column-major std140 bytes cannot feed.
 */
record SpirvInterface(List<Variable> inputs, List<Variable> outputs, boolean rowMajorMember) {
  /** One input or output: its name (empty when stripped), location and GLSL type. */
  record Variable(String name, int location, String glslType) {}

  private static final int MAGIC = 0x07230203;
  private static final int OP_NAME = 5;
  private static final int OP_TYPE_BOOL = 20;
  private static final int OP_TYPE_INT = 21;
  private static final int OP_TYPE_FLOAT = 22;
  private static final int OP_TYPE_VECTOR = 23;
  private static final int OP_TYPE_MATRIX = 24;
  private static final int OP_TYPE_POINTER = 32;
  private static final int OP_VARIABLE = 59;
  private static final int OP_DECORATE = 71;
  private static final int OP_MEMBER_DECORATE = 72;
  private static final int DECORATION_ROW_MAJOR = 4;
  private static final int DECORATION_BUILT_IN = 11;
  private static final int DECORATION_LOCATION = 30;
  private static final int STORAGE_INPUT = 1;
  private static final int STORAGE_OUTPUT = 3;

  SpirvInterface {
    inputs = List.copyOf(inputs);
    outputs = List.copyOf(outputs);
  }

  /** Reads a module; IllegalArgumentException when the bytes are not SPIR-V. */
  static SpirvInterface read(byte[] spirv) {
    if (spirv.length < 20 || spirv.length % 4 != 0)
      throw new IllegalArgumentException("not SPIR-V");
    ByteBuffer b = ByteBuffer.wrap(spirv).order(ByteOrder.LITTLE_ENDIAN);
    if (b.getInt(0) != MAGIC) {
      b.order(ByteOrder.BIG_ENDIAN);
      if (b.getInt(0) != MAGIC) throw new IllegalArgumentException("not SPIR-V (bad magic)");
    }
    int[] w = new int[spirv.length / 4];
    for (int i = 0; i < w.length; i++) w[i] = b.getInt(4 * i);
    Map<Integer, String> names = new HashMap<>();
    Map<Integer, Integer> locations = new HashMap<>();
    Set<Integer> builtIns = new HashSet<>();
    Map<Integer, String> types = new HashMap<>();
    Map<Integer, Integer> pointee = new HashMap<>();
    List<int[]> variables = new ArrayList<>();
    boolean rowMajor = false;
    for (int at = 5; at < w.length; ) {
      int count = w[at] >>> 16;
      int op = w[at] & 0xffff;
      if (count == 0 || at + count > w.length)
        throw new IllegalArgumentException("truncated SPIR-V");
      switch (op) {
        case OP_NAME -> names.put(w[at + 1], string(spirv, b.order(), at + 2, count - 2));
        case OP_DECORATE -> {
          if (w[at + 2] == DECORATION_LOCATION) locations.put(w[at + 1], w[at + 3]);
          if (w[at + 2] == DECORATION_BUILT_IN) builtIns.add(w[at + 1]);
        }
        case OP_MEMBER_DECORATE -> rowMajor |= w[at + 3] == DECORATION_ROW_MAJOR;
        case OP_TYPE_BOOL -> types.put(w[at + 1], "bool");
        case OP_TYPE_INT -> types.put(w[at + 1], w[at + 3] == 1 ? "int" : "uint");
        case OP_TYPE_FLOAT -> types.put(w[at + 1], w[at + 2] == 32 ? "float" : "double");
        case OP_TYPE_VECTOR -> {
          String c = types.get(w[at + 2]);
          String prefix =
              c == null
                  ? "?"
                  : switch (c) {
                    case "float" -> "";
                    case "int" -> "i";
                    case "uint" -> "u";
                    case "bool" -> "b";
                    default -> "d";
                  };
          types.put(w[at + 1], prefix + "vec" + w[at + 3]);
        }
        case OP_TYPE_MATRIX -> {
          String column = types.getOrDefault(w[at + 2], "?");
          int rows = column.charAt(column.length() - 1) - '0';
          int columns = w[at + 3];
          types.put(w[at + 1], columns == rows ? "mat" + columns : "mat" + columns + "x" + rows);
        }
        case OP_TYPE_POINTER -> pointee.put(w[at + 1], w[at + 3]);
        case OP_VARIABLE -> {
          if (w[at + 3] == STORAGE_INPUT || w[at + 3] == STORAGE_OUTPUT) {
            variables.add(new int[] {w[at + 2], w[at + 1], w[at + 3]});
          }
        }
        default -> {}
      }
      at += count;
    }
    List<Variable> in = new ArrayList<>();
    List<Variable> out = new ArrayList<>();
    for (int[] v : variables) {
      int id = v[0];
      if (builtIns.contains(id) || !locations.containsKey(id)) continue;
      String type = types.getOrDefault(pointee.getOrDefault(v[1], -1), "?");
      Variable x = new Variable(names.getOrDefault(id, ""), locations.get(id), type);
      (v[2] == STORAGE_INPUT ? in : out).add(x);
    }
    in.sort(java.util.Comparator.comparingInt(Variable::location));
    out.sort(java.util.Comparator.comparingInt(Variable::location));
    return new SpirvInterface(in, out, rowMajor);
  }

  private static String string(byte[] bytes, ByteOrder order, int word, int words) {
    // Literal strings are UTF-8, nul-terminated, packed little end first in each word.
    byte[] s = new byte[words * 4];
    ByteBuffer b = ByteBuffer.wrap(bytes).order(order);
    ByteBuffer o = ByteBuffer.wrap(s).order(ByteOrder.LITTLE_ENDIAN);
    for (int i = 0; i < words; i++) o.putInt(4 * i, b.getInt(4 * (word + i)));
    int n = 0;
    while (n < s.length && s[n] != 0) n++;
    return new String(s, 0, n, StandardCharsets.UTF_8);
  }

  Variable input(int location) {
    for (Variable v : inputs) if (v.location() == location) return v;
    return null;
  }

  Variable output(int location) {
    for (Variable v : outputs) if (v.location() == location) return v;
    return null;
  }
}
