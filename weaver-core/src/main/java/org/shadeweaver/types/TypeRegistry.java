package org.shadeweaver.types;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Pattern;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.SourceFile;

/**
 * The axes, codes and kinds of semantic types, read from registry files ({@code types.registry} in
 * the standard atom library, plus any in a user's atom folders). Adding an axis or a kind is a data
 * change, never a code change.
 *
 * <pre>
 * axis NAME CODE... : FAMILY...          codes of one property axis, for the listed families
 * axis NAME pairs(AXIS) : FAMILY...      codes X2Y for every pair of AXIS's codes (O2W, T2O, ...)
 * kind NAME FAMILY [any] [opaque] [storage=T] [storage.CODE=T]... [alias=A,B]
 * interpolation-drops AXIS...           axes a varying loses on its way to the fragment stage
 * </pre>
 */
public final class TypeRegistry {
  // Compiled once, not per line or per type code (String.split and String.matches compile each
  // time): loading the registry is part of every cold start.
  private static final Pattern SPACE = Pattern.compile("\\s+");
  private static final Pattern CODE = Pattern.compile("[A-Z][A-Z0-9]*");
  private static final Pattern VARIABLE = Pattern.compile("\\$[A-Za-z][A-Za-z0-9]*");

  private final Map<String, List<Axis>> axesByFamily = new LinkedHashMap<>();
  private final Map<String, Kind> kinds = new LinkedHashMap<>();
  private final Map<String, String> aliases = new HashMap<>();

  /** Per family: code to axis index, so a code names its axis wherever it stands. */
  private final Map<String, Map<String, Integer>> codeIndex = new HashMap<>();

  private final Map<String, SemanticType> parsed = new java.util.concurrent.ConcurrentHashMap<>();
  private final List<String> droppedByInterpolation = new ArrayList<>();

  /** An empty registry, which knows no types until {@link #read} gives it registry files. */
  public TypeRegistry() {}

  /**
   * Reads registry text, reporting malformed lines; returns this registry, extended.
   *
   * @param file a registry file
   * @param diagnostics where malformed lines are reported
   * @return this registry
   */
  public TypeRegistry read(SourceFile file, Diagnostics diagnostics) {
    diagnostics.register(file);
    List<String> lines = file.lines();
    for (int n = 1; n <= lines.size(); n++) {
      String line = stripComment(lines.get(n - 1)).trim();
      if (line.isEmpty()) continue;
      Position at = file.at(n, firstNonBlank(lines.get(n - 1)) + 1);
      if (line.startsWith("axis ")) {
        readAxis(line.substring(5).trim(), at, diagnostics);
      } else if (line.startsWith("kind ")) {
        readKind(line.substring(5).trim(), at, diagnostics);
      } else if (line.startsWith("interpolation-drops ")) {
        droppedByInterpolation.addAll(List.of(SPACE.split(line.substring(20).trim())));
      } else {
        diagnostics.error(
            DiagnosticCode.TYPE_REGISTRY_SYNTAX,
            at,
            "expected 'axis' or 'kind', found '" + SPACE.split(line)[0] + "'");
      }
    }
    parsed.clear();
    return this;
  }

  private static String stripComment(String line) {
    int hash = line.indexOf('#');
    return hash < 0 ? line : line.substring(0, hash);
  }

  private static int firstNonBlank(String line) {
    int i = 0;
    while (i < line.length() && Character.isWhitespace(line.charAt(i))) i++;
    return i;
  }

  private void readAxis(String spec, Position at, Diagnostics diagnostics) {
    int colon = spec.indexOf(':');
    if (colon < 0) {
      diagnostics.error(
          DiagnosticCode.TYPE_REGISTRY_SYNTAX, at, "an axis line needs ': FAMILY' after its codes");
      return;
    }
    String[] head = SPACE.split(spec.substring(0, colon).trim());
    String[] families = SPACE.split(spec.substring(colon + 1).trim());
    if (head.length < 2 || families[0].isEmpty()) {
      diagnostics.error(
          DiagnosticCode.TYPE_REGISTRY_SYNTAX,
          at,
          "an axis line reads 'axis NAME CODE... : FAMILY...'");
      return;
    }
    List<String> codes = new ArrayList<>();
    for (int i = 1; i < head.length; i++) {
      String code = head[i];
      if (code.startsWith("pairs(") && code.endsWith(")")) {
        String source = code.substring(6, code.length() - 1);
        List<String> base = codesOfAxis(source);
        if (base == null) {
          diagnostics.error(
              DiagnosticCode.TYPE_REGISTRY_SYNTAX, at, "unknown axis '" + source + "'");
          return;
        }
        for (String a : base) for (String b : base) if (!a.equals(b)) codes.add(a + "2" + b);
      } else if (CODE.matcher(code).matches()) {
        codes.add(code);
      } else {
        diagnostics.error(
            DiagnosticCode.TYPE_REGISTRY_SYNTAX,
            at,
            "a code is upper-case letters and digits, not '" + code + "'");
        return;
      }
    }
    Axis axis = new Axis(head[0], codes);
    for (String family : families) {
      List<Axis> axes = axesByFamily.computeIfAbsent(family, f -> new ArrayList<>());
      Map<String, Integer> index = codeIndex.computeIfAbsent(family, f -> new HashMap<>());
      for (String code : codes) {
        if (index.containsKey(code)) {
          diagnostics.error(
              DiagnosticCode.TYPE_REGISTRY_SYNTAX,
              at,
              "code '"
                  + code
                  + "' already belongs to axis '"
                  + axes.get(index.get(code)).name()
                  + "' of family '"
                  + family
                  + "'");
          return;
        }
      }
      for (String code : codes) index.put(code, axes.size());
      axes.add(axis);
    }
  }

  private List<String> codesOfAxis(String name) {
    for (List<Axis> axes : axesByFamily.values()) {
      for (Axis a : axes) if (a.name().equals(name)) return a.codes();
    }
    return null;
  }

  private void readKind(String spec, Position at, Diagnostics diagnostics) {
    String[] words = SPACE.split(spec);
    if (words.length < 2) {
      diagnostics.error(
          DiagnosticCode.TYPE_REGISTRY_SYNTAX,
          at,
          "a kind line reads 'kind NAME FAMILY [options]'");
      return;
    }
    String name = words[0];
    String family = words[1];
    boolean any = false;
    boolean opaque = false;
    String storage = null;
    Map<String, String> byCode = new HashMap<>();
    List<String> alias = new ArrayList<>();
    for (int i = 2; i < words.length; i++) {
      String w = words[i];
      if (w.equals("any")) {
        any = true;
      } else if (w.equals("opaque")) {
        opaque = true;
      } else if (w.startsWith("storage=")) {
        storage = w.substring(8);
      } else if (w.startsWith("storage.") && w.contains("=")) {
        byCode.put(w.substring(8, w.indexOf('=')), w.substring(w.indexOf('=') + 1));
      } else if (w.startsWith("alias=")) {
        alias.addAll(List.of(w.substring(6).split(",")));
      } else {
        diagnostics.error(
            DiagnosticCode.TYPE_REGISTRY_SYNTAX, at, "unknown kind option '" + w + "'");
        return;
      }
    }
    axesByFamily.computeIfAbsent(family, f -> new ArrayList<>());
    kinds.put(name, new Kind(name, family, any, opaque, storage, byCode));
    for (String a : alias) aliases.put(a, name);
  }

  /**
   * The type a varying of type {@code type} has when it reaches the fragment stage: interpolation
   * does not keep unit length (space-free paper, section 2.2), so the registry's {@code
   * interpolation-drops} axes become wildcards.
   *
   * @param type the type a vertex stage writes
   * @return the type the fragment stage reads
   */
  public SemanticType afterInterpolation(SemanticType type) {
    SemanticType out = type;
    for (String axis : droppedByInterpolation) out = out.with(axis, null);
    return out;
  }

  /**
   * A cheap test that an identifier might be a type name: its first part names a kind.
   *
   * @param identifier any identifier of atom code
   * @return whether it might name a semantic type
   */
  public boolean looksLikeType(String identifier) {
    int underscore = identifier.indexOf('_');
    String head = underscore < 0 ? identifier : identifier.substring(0, underscore);
    return kinds.containsKey(head) || kinds.containsKey(head + "_") || aliases.containsKey(head);
  }

  /**
   * {@return the kind of that name, or null when the registry declares none}
   *
   * @param name a kind's name, such as {@code VEC3} or {@code VEC_}
   */
  public Kind kind(String name) {
    return kinds.get(name);
  }

  /**
   * {@return the axes of a family, in registry order, or none for a family without axes}
   *
   * @param family a family's name, such as {@code VEC}
   */
  public List<Axis> axes(String family) {
    return axesByFamily.getOrDefault(family, List.of());
  }

  /**
   * Parses a type name such as {@code VEC3_U_W_NOR_F}, {@code VEC3__T__} or {@code VEC3_W_VEC_}:
   * the kind, then codes in any order, empty slots ignored. Reports problems at {@code at} (the
   * position of the name's first character) and returns null.
   *
   * @param text the type's name as written
   * @param at where the name starts, or null for a synthetic position
   * @param diagnostics where problems are reported, or null to drop them
   * @return the type, or null when the name is malformed
   */
  public SemanticType parse(String text, Position at, Diagnostics diagnostics) {
    if (at == null) at = Position.synthetic("type");
    SemanticType cached = parsed.get(text);
    if (cached != null) {
      if (diagnostics != null) warnAlias(text, at, diagnostics);
      return cached;
    }
    SemanticType type = parseUncached(text, at, diagnostics);
    if (type != null) parsed.put(text, type);
    return type;
  }

  /**
   * Parses a name that must be valid (standard library code, tests); throws otherwise.
   *
   * @param text a type name known to be valid
   * @return the type
   */
  public SemanticType parse(String text) {
    Diagnostics d = new Diagnostics();
    SemanticType t = parse(text, Position.synthetic("type"), d);
    if (t == null) throw new IllegalArgumentException(d.list().get(0).message());
    return t;
  }

  private void warnAlias(String text, Position at, Diagnostics diagnostics) {
    String head = text.split("_", -1)[0];
    if (aliases.containsKey(head)) {
      diagnostics.warning(
          DiagnosticCode.TYPE_ALIAS,
          at,
          "'"
              + head
              + "' is the AST paper's name for '"
              + aliases.get(head)
              + "'; write '"
              + aliases.get(head)
              + "'");
    }
  }

  private SemanticType parseUncached(String text, Position at, Diagnostics diagnostics) {
    Diagnostics d = diagnostics == null ? new Diagnostics() : diagnostics;
    String[] parts = text.split("_", -1);
    String head = parts[0];
    Kind kind = kinds.get(head);
    if (kind == null && kinds.containsKey(head + "_")) kind = kinds.get(head + "_");
    if (kind == null && aliases.containsKey(head)) {
      kind = kinds.get(aliases.get(head));
      warnAlias(text, at, d);
    }
    if (kind == null) {
      d.error(
          DiagnosticCode.TYPE_UNKNOWN_KIND,
          at,
          "unknown type '"
              + head
              + "' in '"
              + text
              + "' (kinds: "
              + String.join(", ", kinds.keySet())
              + ")");
      return null;
    }
    List<Axis> axes = axesByFamily.get(kind.family());
    Map<String, Integer> index = codeIndex.getOrDefault(kind.family(), Map.of());
    List<String> slots = new ArrayList<>(java.util.Collections.nCopies(axes.size(), (String) null));
    int column = head.length() + 1;
    boolean ok = true;
    for (int p = 1; p < parts.length; p++) {
      String code = parts[p];
      Position here = new Position(at.path(), at.line(), at.column() + column);
      column += code.length() + 1;
      if (code.isEmpty()) continue;
      int axis;
      if (code.startsWith("$")) {
        axis = variableAxis(axes);
        if (axis < 0 || !VARIABLE.matcher(code).matches()) {
          d.error(
              DiagnosticCode.TYPE_BAD_VARIABLE,
              here,
              "bad type variable '"
                  + code
                  + "' in '"
                  + text
                  + "' (a variable is '$' and a name, standing for a basis)");
          ok = false;
          continue;
        }
      } else {
        Integer found = index.get(code);
        if (found == null) {
          d.error(
              DiagnosticCode.TYPE_UNKNOWN_CODE,
              here,
              "unknown code '" + code + "' in '" + text + "'" + codesHint(axes));
          ok = false;
          continue;
        }
        axis = found;
      }
      if (slots.get(axis) != null) {
        d.error(
            DiagnosticCode.TYPE_AXIS_TWICE,
            here,
            "'"
                + slots.get(axis)
                + "' and '"
                + code
                + "' both give the "
                + axes.get(axis).name()
                + " of '"
                + text
                + "'");
        ok = false;
        continue;
      }
      slots.set(axis, code);
    }
    return ok ? new SemanticType(kind, axes, slots) : null;
  }

  /** Type variables range over the basis axis, the one the space-free paper infers. */
  private static int variableAxis(List<Axis> axes) {
    for (int i = 0; i < axes.size(); i++) if (axes.get(i).name().equals("basis")) return i;
    return -1;
  }

  private static String codesHint(List<Axis> axes) {
    if (axes.isEmpty()) return "; this kind takes no codes";
    StringBuilder out = new StringBuilder(" (codes: ");
    for (int i = 0; i < axes.size(); i++) {
      if (i > 0) out.append("; ");
      out.append(axes.get(i).name()).append(' ');
      List<String> codes = axes.get(i).codes();
      out.append(
          codes.size() > 8
              ? String.join(" ", codes.subList(0, 8)) + " ..."
              : String.join(" ", codes));
    }
    return out.append(')').toString();
  }
}
