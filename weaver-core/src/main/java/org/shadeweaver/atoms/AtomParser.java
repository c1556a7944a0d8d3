package org.shadeweaver.atoms;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.shadeweaver.source.CommentText;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.source.SourceLine;
import org.shadeweaver.types.SemanticType;
import org.shadeweaver.types.TypeRegistry;

/**
 * Reads one atom file: blocks opened by {@code !!! START Name} (or {@code //!!! START Name}) and
 * closed by {@code !!! END Name}, their declaration lines, and their bodies kept byte for byte. On
 * a malformed block it reports, then resynchronizes at the next header, so one run shows every
 * problem in the file.
 */
final class AtomParser {
  private static final Pattern PORT =
      Pattern.compile(
          "([A-Za-z_][A-Za-z0-9_]*)\\s*:\\s*([A-Za-z0-9_$]+)\\s*(?:=\\s*([A-Za-z_][A-Za-z0-9_]*))?\\s*(.*)");
  private static final Pattern NAME = Pattern.compile("[A-Za-z_][A-Za-z0-9_]*");
  // Compiled once: String.split and Pattern.compile per directive were a visible part of loading
  // the standard library in a cold JVM.
  private static final Pattern SPACE = Pattern.compile("\\s+");
  private static final Pattern NAME_LIST_SEPARATOR = Pattern.compile("[\\s,]+");
  private static final Pattern COST = Pattern.compile("cost\\s*=\\s*(\\d{1,6})");

  private final TypeRegistry types;
  private final Diagnostics diagnostics;

  public AtomParser(TypeRegistry types, Diagnostics diagnostics) {
    this.types = types;
    this.diagnostics = diagnostics;
  }

  /** What one file declares. */
  public record Parsed(List<Atom> atoms, List<Routine> routines) {
    public Parsed {
      atoms = List.copyOf(atoms);
      routines = List.copyOf(routines);
    }
  }

  public Parsed parse(SourceFile file) {
    diagnostics.register(file);
    List<Atom> atoms = new ArrayList<>();
    List<Routine> routines = new ArrayList<>();
    if (!file.withinLimits(diagnostics)) return new Parsed(atoms, routines);
    Block open = null;
    List<String> lines = file.lines();
    boolean anyDirective = false;
    for (int n = 1; n <= lines.size(); n++) {
      String line = lines.get(n - 1);
      int start = directiveStart(line);
      if (start < 0) {
        if (open != null) {
          open.body.add(line);
          open.bodySource.add(new SourceLine(file.at(n, 1), line));
        }
        continue;
      }
      anyDirective = true;
      String directive = line.substring(start).trim();
      int column =
          start
              + 1
              + (line.substring(start).length() - line.substring(start).stripLeading().length());
      Position at = file.at(n, column);
      String word = SPACE.split(directive, 2)[0];
      String rest = directive.substring(word.length()).trim();
      switch (word) {
        case "START", "STARTROUTINE", "STARTSTRUCT" -> {
          if (open != null) {
            diagnostics.error(
                DiagnosticCode.ATOM_UNTERMINATED,
                open.position,
                "'" + open.name + "' has no " + open.endWord() + " before the next " + word);
          }
          if (rest.isEmpty()) {
            diagnostics.error(DiagnosticCode.ATOM_BAD_DECLARATION, at, word + " needs a name");
            open = null;
          } else {
            open = new Block(word, rest, at);
            open.checkName(line);
          }
        }
        case "END", "ENDROUTINE", "ENDSTRUCT" -> {
          if (open == null) {
            diagnostics.error(
                DiagnosticCode.ATOM_MISMATCHED_END,
                at,
                word + " '" + rest + "' without a matching START");
            continue;
          }
          if (!word.equals(open.endWord()) || !rest.equals(open.name)) {
            diagnostics.error(
                DiagnosticCode.ATOM_MISMATCHED_END,
                at,
                "'"
                    + word
                    + " "
                    + rest
                    + "' closes '"
                    + open.startWord
                    + " "
                    + open.name
                    + "' opened at "
                    + open.position);
          }
          if (open.startWord.equals("START")) {
            Atom atom = open.toAtom();
            if (atom != null) atoms.add(atom);
          } else {
            Routine routine = open.toRoutine();
            if (routine != null) routines.add(routine);
          }
          open = null;
        }
        default -> {
          if (open == null) {
            diagnostics.error(
                DiagnosticCode.ATOM_OUTSIDE_BLOCK,
                at,
                "declaration '" + word + "' outside any START ... END block");
          } else {
            open.declare(word, rest, line, at);
          }
        }
      }
    }
    if (open != null) {
      diagnostics.error(
          DiagnosticCode.ATOM_UNTERMINATED,
          open.position,
          "'"
              + open.name
              + "' is never closed: expected '!!! "
              + open.endWord()
              + " "
              + open.name
              + "'");
    }
    if (!anyDirective) {
      diagnostics.error(
          DiagnosticCode.FILE_EMPTY,
          file.at(1, 1),
          file.text().isBlank() ? "empty atom file" : "no '!!! START' block in atom file");
    }
    return new Parsed(atoms, routines);
  }

  /** The index just after {@code !!!} or {@code //!!!} when the line is a declaration, else -1. */
  static int directiveStart(String line) {
    int i = 0;
    while (i < line.length() && (line.charAt(i) == ' ' || line.charAt(i) == '\t')) i++;
    if (line.startsWith("!!!", i)) return i + 3;
    if (line.startsWith("//!!!", i)) return i + 5;
    return -1;
  }

  /** A block being read: its header and what its declaration lines said so far. */
  private final class Block {
    final String startWord;
    final String name;
    final Position position;
    final List<String> body = new ArrayList<>();
    final List<SourceLine> bodySource = new ArrayList<>();
    final List<Port> params = new ArrayList<>();
    final List<Port> returns = new ArrayList<>();
    final List<Global> globals = new ArrayList<>();
    final List<String> routines = new ArrayList<>();
    final List<String> structs = new ArrayList<>();
    final List<String> docs = new ArrayList<>();
    final Set<String> resets = new HashSet<>();
    Position costPosition;
    Position resetsPosition;
    Stage stage = Stage.FRAGMENT;
    Operation operation;
    int cost = -1;
    boolean multiAspect;
    boolean unscoped;
    boolean broken;
    boolean badName;

    Block(String startWord, String name, Position position) {
      this.startWord = startWord;
      this.name = name;
      this.position = position;
    }

    String endWord() {
      return "END" + startWord.substring(5);
    }

    /**
     * An atom's name is written into comments of woven shaders, so it holds no control character; a
     * routine's or struct's is a GLSL name, checked like a global's.
     */
    void checkName(String line) {
      Position at =
          new Position(position.path(), position.line(), columnOf(line, name, position.column()));
      if (startWord.equals("START")) {
        for (int i = 0; i < name.length(); i++) {
          if (CommentText.breaksComment(name.charAt(i))) {
            error(
                DiagnosticCode.ATOM_BAD_NAME,
                at,
                String.format(
                    "atom name '%s' holds the control"
                        + " character U+%04X; it is written into comments of woven shaders",
                    CommentText.escape(name), (int) name.charAt(i)));
            return;
          }
        }
      } else if (!NAME.matcher(name).matches()) {
        badName = true;
        error(
            DiagnosticCode.ATOM_BAD_NAME,
            at,
            startWord
                + " names a GLSL "
                + (startWord.equals("STARTROUTINE") ? "function" : "struct")
                + ": letters, digits and '_', not '"
                + name
                + "'");
      } else {
        ReservedNames clash = ReservedNames.of(name, types);
        if (clash != ReservedNames.NONE && clash != ReservedNames.BUILT_IN) {
          badName = true;
          error(
              DiagnosticCode.ATOM_RESERVED_NAME,
              at,
              "'"
                  + name
                  + "' cannot name a "
                  + (startWord.equals("STARTROUTINE") ? "routine" : "struct")
                  + ": it is "
                  + clash.describe());
        }
      }
    }

    void declare(String word, String rest, String line, Position at) {
      boolean isAtom = startWord.equals("START");
      switch (word) {
        case "@param", "@return" -> {
          if (!isAtom) {
            refuse(word, at);
            return;
          }
          Port port = port(word, rest, line, at);
          if (port == null) return;
          List<Port> into = word.equals("@param") ? params : returns;
          for (Port p : params) duplicate(p, port);
          for (Port p : returns) duplicate(p, port);
          into.add(port);
        }
        case "@uniform", "@varying", "@attribute" -> {
          if (!isAtom) {
            refuse(word, at);
            return;
          }
          Port port = port(word, rest, line, at);
          if (port == null) return;
          if (port.defaultGlobal() != null) {
            error(DiagnosticCode.ATOM_BAD_DECLARATION, at, "a global has no default");
            return;
          }
          GlobalKind kind =
              GlobalKind.valueOf(word.substring(1).toUpperCase(java.util.Locale.ROOT));
          globals.add(new Global(port.name(), kind, port.type(), port.doc(), port.position()));
        }
        case "@routine", "@struct" -> {
          for (String n : NAME_LIST_SEPARATOR.split(rest)) {
            if (!NAME.matcher(n).matches()) {
              error(
                  DiagnosticCode.ATOM_BAD_DECLARATION, at, word + " needs a name, not '" + n + "'");
              return;
            }
            (word.equals("@routine") ? routines : structs).add(n);
          }
        }
        case "@stage" -> {
          if (rest.equals("fragment")) {
            stage = Stage.FRAGMENT;
          } else if (rest.equals("vertex")) {
            stage = Stage.VERTEX;
          } else {
            error(
                DiagnosticCode.ATOM_BAD_DECLARATION,
                at,
                "@stage is 'fragment' or 'vertex', not '" + rest + "'");
          }
        }
        case "@coercion" -> {
          Matcher m = COST.matcher(rest);
          if (!m.matches()) {
            error(
                DiagnosticCode.ATOM_BAD_COERCION,
                at,
                "@coercion reads 'cost=N' with N a whole number");
            return;
          }
          cost = Integer.parseInt(m.group(1));
          costPosition = at;
        }
        case "@resets" -> {
          for (String axis : NAME_LIST_SEPARATOR.split(rest)) if (!axis.isEmpty()) resets.add(axis);
          if (resetsPosition == null) resetsPosition = at;
        }
        case "@operation" -> {
          operation = Operation.named(rest);
          if (operation == null) {
            error(
                DiagnosticCode.ATOM_BAD_DECLARATION,
                at,
                "@operation is 'independent'," + " 'dependent' or 'metric', not '" + rest + "'");
          }
        }
        case "@multi-aspect" -> multiAspect = noArguments(word, rest, at) || multiAspect;
        case "@unscoped" -> unscoped = noArguments(word, rest, at) || unscoped;
        case "@doc" -> docs.add(rest);
        default ->
            error(
                DiagnosticCode.ATOM_UNKNOWN_DIRECTIVE,
                at,
                "unknown declaration '"
                    + word
                    + "' (known: @param @return @uniform @varying @attribute @stage @routine @struct"
                    + " @coercion @resets @operation @multi-aspect @unscoped @doc)");
      }
    }

    /** True for a directive that takes nothing after it; reports text that follows it. */
    private boolean noArguments(String word, String rest, Position at) {
      if (rest.isEmpty()) return true;
      error(
          DiagnosticCode.ATOM_BAD_DECLARATION,
          at,
          word + " takes nothing after it, not '" + rest + "'");
      return false;
    }

    private void refuse(String word, Position at) {
      error(
          DiagnosticCode.ATOM_BAD_DECLARATION,
          at,
          word + " belongs in an atom, not in " + startWord);
    }

    private void duplicate(Port existing, Port added) {
      if (existing.name().equals(added.name())) {
        error(
            DiagnosticCode.ATOM_DUPLICATE_PORT,
            added.position(),
            "'" + name + "' already has a port '" + added.name() + "' at " + existing.position());
      }
    }

    private Port port(String word, String rest, String line, Position at) {
      Matcher m = PORT.matcher(rest);
      if (!m.matches()) {
        error(
            DiagnosticCode.ATOM_BAD_DECLARATION,
            at,
            word
                + " reads 'name:TYPE"
                + (word.equals("@param") ? " [= global]" : "")
                + " [doc]', not '"
                + rest
                + "'");
        return null;
      }
      if (m.group(3) != null && !word.equals("@param")) {
        error(DiagnosticCode.ATOM_BAD_DECLARATION, at, "only a @param has a default global");
        return null;
      }
      int nameColumn = columnOf(line, m.group(1), at.column());
      int typeColumn = columnOf(line, m.group(2), nameColumn);
      Position typeAt = new Position(at.path(), at.line(), typeColumn);
      if (!separated(rest, m.end(2))) {
        error(
            DiagnosticCode.ATOM_BAD_DECLARATION,
            new Position(at.path(), at.line(), typeColumn + m.group(2).length()),
            "unexpected '"
                + rest.charAt(m.end(2))
                + "' in the"
                + " type of '"
                + m.group(1)
                + "': a type is letters, digits, '_' and '$', and a doc"
                + " follows it after a blank");
        return null;
      }
      if (m.group(3) != null && !separated(rest, m.end(3))) {
        error(
            DiagnosticCode.ATOM_BAD_DECLARATION,
            at,
            "unexpected '"
                + rest.charAt(m.end(3))
                + "' after the default '"
                + m.group(3)
                + "' of '"
                + m.group(1)
                + "': a default is the"
                + " name of a global, and a doc follows it after a blank");
        return null;
      }
      if (m.group(4).startsWith("=")) {
        error(
            DiagnosticCode.ATOM_BAD_DECLARATION,
            at,
            "the default of '"
                + m.group(1)
                + "' is the"
                + " name of a global (letters, digits and '_'), not '"
                + m.group(4).substring(1).trim()
                + "'");
        return null;
      }
      SemanticType type = types.parse(m.group(2), typeAt, diagnostics);
      if (type == null) {
        broken = true;
        return null;
      }
      return new Port(
          m.group(1),
          type,
          m.group(3),
          m.group(4).trim(),
          new Position(at.path(), at.line(), nameColumn));
    }

    private void error(DiagnosticCode code, Position at, String message) {
      diagnostics.error(code, at, message);
      broken = true;
    }

    Atom toAtom() {
      if (cost >= 0) checkCoercion();
      if (cost < 0) {
        for (Port r : returns) {
          if (r.type().isOpaque()) {
            error(
                DiagnosticCode.ATOM_OPAQUE_RETURN,
                r.position(),
                "return '"
                    + r.name()
                    + "' has the"
                    + " opaque type "
                    + r.type()
                    + ", which GLSL cannot assign");
          } else if (r.type().storage() == null) {
            error(
                DiagnosticCode.ATOM_NO_STORAGE,
                r.position(),
                "return '"
                    + r.name()
                    + "' of type "
                    + r.type()
                    + " has no GLSL storage type; give it a dimension");
          }
        }
      }
      String text = String.join("\n", body);
      checkNames(text);
      checkStage();
      checkShape();
      if (broken) return null;
      return new Atom(
          name,
          stage,
          params,
          returns,
          globals,
          routines,
          structs,
          cost,
          resets,
          multiAspect,
          unscoped,
          docs,
          operation != null ? operation : defaultOperation(),
          text,
          bodySource,
          position,
          null);
    }

    /** Metric for an atom with basis variables (the safe class), else independent. */
    private Operation defaultOperation() {
      for (Port p : params) if (p.type().hasVariables()) return Operation.METRIC;
      for (Port p : returns) if (p.type().hasVariables()) return Operation.METRIC;
      return Operation.INDEPENDENT;
    }

    /**
     * Ports and globals against {@link ReservedNames}. A port is renamed in the woven shader, so a
     * reserved prefix or a profile's name is fine; a keyword or type never is, nor a built-in the
     * body calls (the call would be renamed too). A global keeps its name: only a built-in is
     * allowed, when no body calls it (checked by the library, which sees every body).
     */
    private void checkNames(String text) {
      Set<String> calls = null;
      List<Port> ports = new ArrayList<>(params);
      ports.addAll(returns);
      for (Port p : ports) {
        ReservedNames clash = ReservedNames.of(p.name(), types);
        if (clash == ReservedNames.BUILT_IN) {
          if (calls == null) calls = Identifiers.calls(text);
          if (!calls.contains(p.name())) continue;
          error(
              DiagnosticCode.ATOM_RESERVED_NAME,
              p.position(),
              "'"
                  + p.name()
                  + "' cannot name a"
                  + " port of '"
                  + name
                  + "': it is a GLSL built-in function the body calls, and renaming"
                  + " the port would rename the call");
        } else if (clash == ReservedNames.KEYWORD || clash == ReservedNames.TYPE_MACRO) {
          error(
              DiagnosticCode.ATOM_RESERVED_NAME,
              p.position(),
              "'"
                  + p.name()
                  + "' cannot name a"
                  + " port of '"
                  + name
                  + "': it is "
                  + clash.describe());
        }
      }
      for (Global g : globals) {
        ReservedNames clash = ReservedNames.of(g.name(), types);
        if (clash != ReservedNames.NONE && clash != ReservedNames.BUILT_IN) {
          error(
              DiagnosticCode.ATOM_RESERVED_NAME,
              g.position(),
              "'"
                  + g.name()
                  + "' cannot name a"
                  + " global: it is "
                  + clash.describe()
                  + ", and a global keeps its name in the woven"
                  + " shader");
        }
      }
    }

    /**
     * A fragment atom reads no mesh attribute; a coercion (inserted any number of times) is never
     * {@code @unscoped}; {@code @resets} belongs to coercions.
     */
    private void checkStage() {
      if (stage == Stage.FRAGMENT) {
        for (Global g : globals) {
          if (g.kind() == GlobalKind.ATTRIBUTE) {
            error(
                DiagnosticCode.ATOM_WRONG_STAGE,
                g.position(),
                "fragment atom '"
                    + name
                    + "' declares"
                    + " @attribute '"
                    + g.name()
                    + "'; mesh attributes are read by vertex atoms"
                    + " ('@stage vertex') only");
          }
        }
      }
      if (unscoped && cost >= 0) {
        error(
            DiagnosticCode.ATOM_BAD_UNSCOPED,
            position,
            "coercion '"
                + name
                + "' cannot be"
                + " @unscoped: a coercion is woven in wherever needed, and its locals would be declared"
                + " twice in main's scope");
      }
      if (!resets.isEmpty() && cost < 0) {
        error(
            DiagnosticCode.ATOM_BAD_COERCION,
            resetsPosition,
            "'" + name + "' declares @resets, which only a" + " coercion (@coercion cost=N) has");
      }
    }

    private void checkCoercion() {
      if (params.size() != 1 || returns.size() != 1) {
        error(
            DiagnosticCode.ATOM_BAD_COERCION,
            costPosition,
            "a coercion has exactly one @param and"
                + " one @return ('"
                + name
                + "' has "
                + params.size()
                + " and "
                + returns.size()
                + ")");
        return;
      }
      SemanticType ret = returns.get(0).type();
      for (String axis : resets) {
        if (ret.axes().stream().noneMatch(a -> a.name().equals(axis))) {
          error(
              DiagnosticCode.ATOM_BAD_COERCION,
              costPosition,
              "@resets names '" + axis + "', which is no axis of " + ret);
        }
      }
      SemanticType param = params.get(0).type();
      if (ret.kind().isAny() != param.kind().isAny() && ret.kind().isAny()) {
        error(
            DiagnosticCode.ATOM_BAD_COERCION,
            returns.get(0).position(),
            "the return of coercion '"
                + name
                + "' has no dimension, but its param has one to carry");
      }
    }

    /** A body the weaver can write between its own lines without breaking them. */
    private boolean checkShape() {
      BodyShape.Problem p = BodyShape.check(bodySource);
      if (p != null) error(DiagnosticCode.ATOM_BODY_UNBALANCED, p.position(), p.message());
      return p == null;
    }

    /** The routine or struct; null when its name is unusable or its body not self-contained. */
    Routine toRoutine() {
      boolean selfContained = checkShape();
      if (badName || !selfContained) return null;
      return new Routine(
          name,
          startWord.equals("STARTSTRUCT"),
          String.join("\n", body),
          bodySource,
          routines,
          structs,
          position);
    }
  }

  /** True when {@code text} ends at {@code end} or goes on with a blank or {@code =} there. */
  private static boolean separated(String text, int end) {
    return end >= text.length()
        || Character.isWhitespace(text.charAt(end))
        || text.charAt(end) == '=';
  }

  private static int columnOf(String line, String token, int from) {
    int i = line.indexOf(token, Math.max(0, from - 1));
    return i < 0 ? from : i + 1;
  }
}
