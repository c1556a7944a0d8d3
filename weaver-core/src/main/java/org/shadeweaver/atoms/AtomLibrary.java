package org.shadeweaver.atoms;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.net.JarURLConnection;
import java.net.URL;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.jar.JarFile;
import java.util.stream.Stream;
import java.util.zip.ZipEntry;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.types.TypeRegistry;

/**
 * Every atom, routine, struct and global that the loaded atom files declare, checked together: a
 * name means one thing everywhere. The standard library comes from the classpath (the weaver-atoms
 * jar); a user's folders add to it, and may extend the type registry with a {@code types.registry}
 * file of their own.
 */
public final class AtomLibrary {
  /** Classpath folder of the standard library. */
  public static final String STANDARD_ROOT = "weaver/std/";

  /**
   * Separates a variant's name from its atom's: {@code NormalizeDirection@unguarded} is the
   * unguarded variant of {@code NormalizeDirection}, used instead of it when a weave asks for the
   * variant {@code unguarded}. Variants trade accuracy for speed; they never stand on their own in
   * the coercion search.
   */
  public static final String VARIANT = "@";

  /**
   * The variant the weaver itself asks for in the vertex stage (a coercion's version that reads
   * mesh attributes instead of varyings); not one a user chooses.
   */
  public static final String VERTEX_STAGE_VARIANT = "vertex-stage";

  /**
   * The variant the weaver itself asks for of a basis change by a transform the application
   * declared unitary (a normal by the matrix itself instead of its inverse transpose); not one a
   * user chooses, since it is right only for a unitary transform.
   */
  public static final String UNITARY_VARIANT = "unitary";

  /**
   * The variants only the weaver asks for: {@link #VERTEX_STAGE_VARIANT}, {@link #UNITARY_VARIANT}.
   */
  public static final Set<String> WEAVER_VARIANTS = Set.of(VERTEX_STAGE_VARIANT, UNITARY_VARIANT);

  /** File extensions read as atom files in a folder. */
  public static final List<String> EXTENSIONS = List.of(".atom", ".glsl");

  private final TypeRegistry types;
  private final Map<String, Atom> atoms = new LinkedHashMap<>();
  private final Map<String, Routine> routines = new LinkedHashMap<>();
  private final Map<String, Global> globals = new LinkedHashMap<>();
  private final List<Atom> coercions = new ArrayList<>();

  private AtomLibrary(TypeRegistry types) {
    this.types = types;
  }

  /**
   * A library and what loading it reported.
   *
   * @param library the atoms loaded, usable only when there are no errors
   * @param diagnostics every problem the atom files had, warnings included
   */
  public record Loaded(AtomLibrary library, List<Diagnostic> diagnostics) {
    /**
     * Copies the diagnostics.
     *
     * @param library the atoms loaded, usable only when there are no errors
     * @param diagnostics every problem the atom files had, warnings included
     */
    public Loaded {
      diagnostics = List.copyOf(diagnostics);
    }

    /** {@return whether loading reported an error, so the library must not be used} */
    public boolean hasErrors() {
      return diagnostics.stream().anyMatch(Diagnostic::isError);
    }
  }

  /**
   * The standard library alone.
   *
   * @return the standard atoms and types, with any problems they have (none, unless a build broke)
   */
  public static Loaded standard() {
    return load(List.of());
  }

  /**
   * The standard library plus the atom files found (recursively) in each folder.
   *
   * @param folders the user's atom folders, each searched recursively
   * @return the library and what loading reported
   */
  public static Loaded load(List<Path> folders) {
    return load(folders, true);
  }

  /**
   * Atom files from folders, with or without the standard library's atoms (its types always).
   *
   * @param folders the user's atom folders, each searched recursively
   * @param withStandardAtoms whether the standard atoms are loaded, too
   * @return the library and what loading reported
   */
  public static Loaded load(List<Path> folders, boolean withStandardAtoms) {
    Diagnostics diagnostics = new Diagnostics();
    TypeRegistry types = standardTypes(diagnostics);
    List<SourceFile> files = new ArrayList<>();
    for (Path folder : folders) collect(folder, types, files, diagnostics);
    return build(types, files, withStandardAtoms, diagnostics);
  }

  /**
   * The standard library (when asked) plus atom files given as text, for tools that hold files in
   * memory (an editor, a test). {@code registries} extend the type registry first.
   *
   * @param registries type registry files, read after the standard one
   * @param files atom files
   * @param withStandardAtoms whether the standard atoms are loaded, too
   * @return the library and what loading reported
   */
  public static Loaded fromSources(
      List<SourceFile> registries, List<SourceFile> files, boolean withStandardAtoms) {
    Diagnostics diagnostics = new Diagnostics();
    TypeRegistry types = standardTypes(diagnostics);
    for (SourceFile r : registries) types.read(r, diagnostics);
    return build(types, files, withStandardAtoms, diagnostics);
  }

  private static TypeRegistry standardTypes(Diagnostics diagnostics) {
    TypeRegistry types = new TypeRegistry();
    types.read(
        new SourceFile("classpath:weaver/types.registry", resource("weaver/types.registry")),
        diagnostics);
    return types;
  }

  private static Loaded build(
      TypeRegistry types,
      List<SourceFile> extra,
      boolean withStandardAtoms,
      Diagnostics diagnostics) {
    List<SourceFile> files = new ArrayList<>();
    if (withStandardAtoms) {
      for (String name : resource(STANDARD_ROOT + "index.txt").split("\n")) {
        String trimmed = name.trim();
        if (trimmed.isEmpty() || trimmed.startsWith("#")) continue;
        files.add(
            new SourceFile(
                "classpath:" + STANDARD_ROOT + trimmed, resource(STANDARD_ROOT + trimmed)));
      }
    }
    files.addAll(extra);
    AtomLibrary library = new AtomLibrary(types);
    AtomParser parser = new AtomParser(types, diagnostics);
    for (SourceFile file : files) {
      AtomParser.Parsed parsed = parser.parse(file);
      for (Routine r : parsed.routines()) library.addRoutine(r, diagnostics);
      for (Atom a : parsed.atoms()) library.addAtom(a, diagnostics);
    }
    library.checkReferences(diagnostics);
    library.coercions.sort(Comparator.comparingInt(Atom::cost).thenComparing(Atom::name));
    return new Loaded(library, diagnostics.list());
  }

  private static void collect(
      Path folder, TypeRegistry types, List<SourceFile> files, Diagnostics diagnostics) {
    if (!Files.isDirectory(folder)) {
      diagnostics.error(
          DiagnosticCode.FILE_UNREADABLE,
          new Position(folder.toString(), 1, 1),
          "not a folder of atom files");
      return;
    }
    List<Path> paths;
    try (Stream<Path> walk = Files.walk(folder)) {
      paths = walk.filter(Files::isRegularFile).sorted().toList();
    } catch (IOException e) {
      diagnostics.error(
          DiagnosticCode.FILE_UNREADABLE,
          new Position(folder.toString(), 1, 1),
          "cannot list folder: " + e.getMessage());
      return;
    }
    for (Path p : paths) {
      String name = p.getFileName().toString();
      if (name.equals("types.registry")) {
        SourceFile file = SourceFile.read(p, diagnostics);
        if (file != null) types.read(file, diagnostics);
      }
    }
    for (Path p : paths) {
      String name = p.getFileName().toString();
      if (EXTENSIONS.stream().anyMatch(name::endsWith)) {
        SourceFile file = SourceFile.read(p, diagnostics);
        if (file != null) files.add(file);
      }
    }
  }

  /** The standard library's files are read from the jar once per process (they cannot change). */
  private static final Map<String, String> RESOURCES =
      new java.util.concurrent.ConcurrentHashMap<>();

  static String resource(String name) {
    return RESOURCES.computeIfAbsent(name, AtomLibrary::readResource);
  }

  /**
   * Reads one resource of the standard library: from the entries of the jar that holds it, the
   * usual case, else through the class loader. A class loader looks each resource up anew, about
   * 0.3 ms apiece in a cold JVM, and for the hundred standard files that was a tenth of a cold
   * {@code weaver weave}.
   */
  private static String readResource(String name) {
    JarFile jar = StandardJar.FILE;
    ZipEntry entry = jar == null ? null : jar.getEntry(name);
    if (entry != null) {
      try (InputStream in = jar.getInputStream(entry)) {
        return new String(in.readAllBytes(), StandardCharsets.UTF_8);
      } catch (IOException e) {
        throw new UncheckedIOException(e);
      }
    }
    try (InputStream in = AtomLibrary.class.getClassLoader().getResourceAsStream(name)) {
      if (in == null) {
        throw new IllegalStateException(
            "classpath resource '"
                + name
                + "' is missing: is the weaver-atoms jar on the classpath?");
      }
      return new String(in.readAllBytes(), StandardCharsets.UTF_8);
    } catch (IOException e) {
      throw new UncheckedIOException(e);
    }
  }

  /** The jar the standard type registry comes from, opened once; null when it is not in a jar. */
  private static final class StandardJar {
    static final JarFile FILE = open();

    private static JarFile open() {
      URL url = AtomLibrary.class.getClassLoader().getResource("weaver/types.registry");
      if (url == null || !"jar".equals(url.getProtocol())) return null;
      try {
        // The connection's cached jar, shared and kept open for the process, as the class
        // loader keeps its own.
        return ((JarURLConnection) url.openConnection()).getJarFile();
      } catch (IOException | ClassCastException e) {
        return null;
      }
    }
  }

  private void addRoutine(Routine routine, Diagnostics diagnostics) {
    Routine before = routines.putIfAbsent(routine.name(), routine);
    if (before != null) {
      diagnostics.error(
          DiagnosticCode.ATOM_DUPLICATE,
          routine.position(),
          (routine.isStruct() ? "struct '" : "routine '")
              + routine.name()
              + "' is already defined at "
              + before.position());
    }
  }

  private void addAtom(Atom atom, Diagnostics diagnostics) {
    Atom before = atoms.putIfAbsent(atom.name(), atom);
    if (before != null) {
      diagnostics.error(
          DiagnosticCode.ATOM_DUPLICATE,
          atom.position(),
          "atom '" + atom.name() + "' is already defined at " + before.position());
      return;
    }
    for (Global g : atom.globals()) {
      Global known = globals.putIfAbsent(g.name(), g);
      if (known != null && (!known.type().equals(g.type()) || known.kind() != g.kind())) {
        diagnostics.error(
            DiagnosticCode.ATOM_GLOBAL_CONFLICT,
            g.position(),
            "global '"
                + g.name()
                + "' is declared here as "
                + g.kind().directive()
                + " "
                + g.type()
                + " but at "
                + known.position()
                + " as "
                + known.kind().directive()
                + " "
                + known.type()
                + "; a global means one thing everywhere");
      }
    }
    if (atom.isCoercion()) coercions.add(atom);
  }

  private void checkReferences(Diagnostics diagnostics) {
    for (Atom atom : atoms.values()) {
      checkUses(atom.name(), atom.routines(), atom.structs(), atom.position(), diagnostics);
      for (Port p : atom.params()) {
        if (p.defaultGlobal() != null
            && atom.global(p.defaultGlobal()) == null
            && !globals.containsKey(p.defaultGlobal())) {
          diagnostics.error(
              DiagnosticCode.ATOM_UNKNOWN_DEFAULT,
              p.position(),
              "default '"
                  + p.defaultGlobal()
                  + "' of param '"
                  + p.name()
                  + "' is no declared global");
        }
      }
      if (atom.stage() == Stage.FRAGMENT) checkFragmentReads(atom, diagnostics);
      checkRoutineNames(atom, diagnostics);
    }
    for (Routine r : routines.values()) {
      checkUses(r.name(), r.routines(), r.structs(), r.position(), diagnostics);
    }
    checkHiddenBuiltins(diagnostics);
  }

  /**
   * A routine or struct keeps its name in the woven shader, so no global may take it, and no port
   * of an atom that uses it: renaming the port would rename the call or the type too.
   */
  private void checkRoutineNames(Atom atom, Diagnostics diagnostics) {
    for (Global g : atom.globals()) {
      Routine r = routines.get(g.name());
      if (r != null) {
        diagnostics.error(
            DiagnosticCode.ATOM_RESERVED_NAME,
            g.position(),
            "global '"
                + g.name()
                + "' has the name of the "
                + (r.isStruct() ? "struct" : "routine")
                + " defined at "
                + r.position()
                + "; both keep their names in the woven shader");
      }
    }
    Set<String> used = new HashSet<>(atom.routines());
    used.addAll(atom.structs());
    List<Port> ports = new ArrayList<>(atom.params());
    ports.addAll(atom.returns());
    for (Port p : ports) {
      if (used.contains(p.name())) {
        diagnostics.error(
            DiagnosticCode.ATOM_RESERVED_NAME,
            p.position(),
            "port '"
                + p.name()
                + "' of '"
                + atom.name()
                + "' has the name of a routine or struct it uses; renaming the port would"
                + " rename its uses too");
      }
    }
  }

  /**
   * A fragment atom can read no mesh attribute, neither through a param's default nor in its body
   * (any global of the library named in a body is declared by the woven shader).
   */
  private void checkFragmentReads(Atom atom, Diagnostics diagnostics) {
    for (Port p : atom.params()) {
      Global g = p.defaultGlobal() == null ? null : globals.get(p.defaultGlobal());
      if (g != null && atom.global(g.name()) == null && g.kind() == GlobalKind.ATTRIBUTE) {
        diagnostics.error(
            DiagnosticCode.ATOM_WRONG_STAGE,
            p.position(),
            "the default of param '"
                + p.name()
                + "' of fragment atom '"
                + atom.name()
                + "' is the mesh attribute '"
                + g.name()
                + "' ("
                + g.position()
                + "), which only vertex atoms can read");
      }
    }
    for (String id : atom.bodyLocals()) {
      Global g = globals.get(id);
      if (g != null && atom.global(id) == null && g.kind() == GlobalKind.ATTRIBUTE) {
        diagnostics.error(
            DiagnosticCode.ATOM_WRONG_STAGE,
            atom.position(),
            "the body of fragment atom '"
                + atom.name()
                + "' names the mesh attribute '"
                + id
                + "' ("
                + g.position()
                + "), which"
                + " only vertex atoms can read");
      }
    }
  }

  /**
   * A global named like a built-in function hides the function from every body of a woven shader
   * that declares it (the standard library's {@code tan} does, harmlessly): an error when any body
   * calls that function. Reported where the library's user wrote something: at the global, or at
   * the calling atom when the global is the standard library's.
   */
  private void checkHiddenBuiltins(Diagnostics diagnostics) {
    List<Global> builtins = new ArrayList<>();
    for (Global g : globals.values()) {
      if (ReservedNames.of(g.name(), types) == ReservedNames.BUILT_IN) builtins.add(g);
    }
    if (builtins.isEmpty()) return;
    Map<String, Position> callers = new LinkedHashMap<>();
    Map<String, String> callerNames = new LinkedHashMap<>();
    for (Atom a : atoms.values()) {
      for (String c : Identifiers.calls(a.body())) {
        if (callers.putIfAbsent(c, a.position()) == null)
          callerNames.put(c, "atom '" + a.name() + "'");
      }
    }
    for (Routine r : routines.values()) {
      for (String c : Identifiers.calls(r.body())) {
        if (callers.putIfAbsent(c, r.position()) == null)
          callerNames.put(c, "routine '" + r.name() + "'");
      }
    }
    for (Global g : builtins) {
      Position call = callers.get(g.name());
      if (call == null) continue;
      boolean standard = g.position().path().startsWith("classpath:");
      diagnostics.error(
          DiagnosticCode.ATOM_RESERVED_NAME,
          standard ? call : g.position(),
          "global '"
              + g.name()
              + "' ("
              + g.position()
              + ") is named like a GLSL built-in function, which "
              + callerNames.get(g.name())
              + " ("
              + call
              + ") calls; in a woven shader the global would"
              + " hide the function");
    }
  }

  private void checkUses(
      String user,
      List<String> usedRoutines,
      List<String> usedStructs,
      Position at,
      Diagnostics diagnostics) {
    for (String r : usedRoutines) {
      Routine found = routines.get(r);
      if (found == null || found.isStruct()) {
        diagnostics.error(
            DiagnosticCode.ATOM_UNKNOWN_ROUTINE,
            at,
            "'" + user + "' uses routine '" + r + "', which no STARTROUTINE defines");
      }
    }
    for (String s : usedStructs) {
      Routine found = routines.get(s);
      if (found == null || !found.isStruct()) {
        diagnostics.error(
            DiagnosticCode.ATOM_UNKNOWN_STRUCT,
            at,
            "'" + user + "' uses struct '" + s + "', which no STARTSTRUCT defines");
      }
    }
  }

  /**
   * {@return the type registry the atoms' types were parsed with; trees parse their types with it
   * too}
   */
  public TypeRegistry types() {
    return types;
  }

  /**
   * {@return the atom of that name, or null when the library has none}
   *
   * @param name an atom's name, a variant's with its {@code @variant}
   */
  public Atom atom(String name) {
    return atoms.get(name);
  }

  /**
   * Every atom, in load order.
   *
   * @return the atoms
   */
  public List<Atom> atoms() {
    return List.copyOf(atoms.values());
  }

  /** By return name, the first vertex-stage atom (load order, no variant) that returns it. */
  private volatile Map<String, Atom> vertexProviders;

  /**
   * The first vertex-stage atom in load order (variants aside) with a return of that name.
   *
   * @param varying a varying's name, as a fragment atom reads it
   * @return the vertex atom that writes it, or null
   */
  public Atom vertexProvider(String varying) {
    Map<String, Atom> index = vertexProviders;
    if (index == null) {
      Map<String, Atom> built = new HashMap<>();
      for (Atom a : atoms.values()) {
        if (a.stage() != Stage.VERTEX || a.name().contains(VARIANT)) continue;
        for (Port r : a.returns()) built.putIfAbsent(r.name(), a);
      }
      vertexProviders = index = Map.copyOf(built);
    }
    return index.get(varying);
  }

  /**
   * The coercion atoms, by increasing cost then name: the order the search tries them.
   *
   * @return the coercions
   */
  public List<Atom> coercions() {
    return coercions(List.of());
  }

  /**
   * The coercions with the given variants: each replaced by its first variant that exists, variants
   * themselves left out otherwise, in cost-then-name order of the atoms they replace.
   *
   * @param variants the variant names asked for, in order of preference
   * @return the coercions the search may use
   */
  public List<Atom> coercions(List<String> variants) {
    List<Atom> out = new ArrayList<>();
    for (Atom c : coercions) {
      if (!c.name().contains(VARIANT)) out.add(resolve(c.name(), variants));
    }
    return List.copyOf(out);
  }

  /**
   * The atom a node of atom {@code name} uses with these variants: the first that exists.
   *
   * @param name the atom a node names
   * @param variants the variant names asked for, in order of preference
   * @return the atom, or null when there is no atom {@code name}
   */
  public Atom resolve(String name, List<String> variants) {
    for (String v : variants) {
      Atom variant = atoms.get(name + VARIANT + v);
      if (variant != null) return variant;
    }
    return atoms.get(name);
  }

  /**
   * {@return the global of that name, as the first atom that declared it gives it, or null}
   *
   * @param name a global's name
   */
  public Global global(String name) {
    return globals.get(name);
  }

  /**
   * {@return the routine or struct of that name, or null}
   *
   * @param name a routine's or struct's name
   */
  public Routine routine(String name) {
    return routines.get(name);
  }

  /** {@return every routine and struct, in load order} */
  public List<Routine> routines() {
    return List.copyOf(routines.values());
  }

  /**
   * The global an atom reads under {@code name}: one it declares, or a library global that one of
   * its params defaults to or its body names; null when it reads none of that name. A tree node's
   * bindings ({@code node fill = LightVector(lightPos_w = fillPos)}) name these.
   *
   * @param atom the atom
   * @param name a global's name
   * @return the global it reads under that name, or null
   */
  public Global readGlobal(Atom atom, String name) {
    Global own = atom.global(name);
    if (own != null) return own;
    boolean read = atom.identifiers().contains(name);
    for (Port p : atom.params()) read |= name.equals(p.defaultGlobal());
    return read ? global(name) : null;
  }

  /**
   * Why {@code name} cannot name a global of a woven shader (a GLSL keyword, a built-in, a type
   * macro, a reserved prefix, a name the shader declares itself, a routine), or null when it can.
   *
   * @param name a name a tree binds a global to
   * @return why it cannot be used, or null
   */
  public String nameClash(String name) {
    ReservedNames clash = ReservedNames.of(name, types);
    if (clash != ReservedNames.NONE) return clash.describe();
    if (routines.containsKey(name)) return "a routine of the atom library";
    return null;
  }
}
