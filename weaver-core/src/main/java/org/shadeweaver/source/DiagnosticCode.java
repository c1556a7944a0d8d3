package org.shadeweaver.source;

/**
 * Every diagnostic the weaver reports, with a stable code grouped by phase: F files, Y types, A
 * atoms, T trees, W weaving, V validation, S scenes, L limits, U command-line usage, I the weaver's
 * own faults. Codes never change meaning; new ones are appended. Each code has a {@link Category},
 * which says who must act on its errors; the command line's exit code comes from it.
 */
public enum DiagnosticCode {
  /** A file cannot be read: it is missing, a folder, or unreadable. */
  FILE_UNREADABLE("F001"),
  /**
   * A file is not UTF-8 text (a NUL byte or a malformed sequence), so it cannot be quoted in a
   * diagnostic.
   */
  FILE_NOT_TEXT("F002"),
  /** An atom file is empty or holds no {@code !!! START} block. */
  FILE_EMPTY("F003"),

  /** A semantic type names a kind the type registry does not declare. */
  TYPE_UNKNOWN_KIND("Y001"),
  /** A semantic type holds a code that no axis of its kind declares. */
  TYPE_UNKNOWN_CODE("Y002"),
  /** A semantic type gives two codes of the same axis. */
  TYPE_AXIS_TWICE("Y003"),
  /**
   * A type is spelled with the AST paper's name for a code; the message names the registry's
   * spelling.
   */
  TYPE_ALIAS("Y004"),
  /** A line of the type registry is neither an {@code axis} nor a {@code kind} declaration. */
  TYPE_REGISTRY_SYNTAX("Y005"),
  /** A type variable ({@code $s}) is malformed or stands where the axis takes no variable. */
  TYPE_BAD_VARIABLE("Y006"),

  /** An atom file's {@code !!! START} block has no matching {@code !!! END}. */
  ATOM_UNTERMINATED("A001"),
  /** An {@code !!! END} names no open block, or another one. */
  ATOM_MISMATCHED_END("A002"),
  /** An atom block holds an {@code @}-declaration the weaver does not know. */
  ATOM_UNKNOWN_DIRECTIVE("A003"),
  /** An {@code @}-declaration is malformed: a missing name or type, a global without a default. */
  ATOM_BAD_DECLARATION("A004"),
  /** Two atoms, routines or structs share a name in one library. */
  ATOM_DUPLICATE("A005"),
  /** One atom declares two params or returns of the same name. */
  ATOM_DUPLICATE_PORT("A006"),
  /** Two atoms declare the same global with different types or kinds. */
  ATOM_GLOBAL_CONFLICT("A007"),
  /**
   * A coercion atom's {@code @coercion} line is malformed, or its params and returns do not make a
   * coercion.
   */
  ATOM_BAD_COERCION("A008"),
  /** An atom uses a routine that no file of the library defines. */
  ATOM_UNKNOWN_ROUTINE("A009"),
  /** An atom uses a struct that no file of the library defines. */
  ATOM_UNKNOWN_STRUCT("A010"),
  /** A param's default names no global of the atom. */
  ATOM_UNKNOWN_DEFAULT("A011"),
  /** A declaration stands outside any {@code !!! START} block. */
  ATOM_OUTSIDE_BLOCK("A012"),
  /** A return's type has no GLSL storage (its kind maps to no GLSL type). */
  ATOM_NO_STORAGE("A013"),
  /** A return has an opaque type (a sampler), which GLSL cannot assign. */
  ATOM_OPAQUE_RETURN("A014"),
  /** Retired: no phase reports it now; kept so that no later code takes its meaning. */
  ATOM_NESTED_BLOCK("A015"),

  /** A tree statement does not parse; the message says what was expected. */
  TREE_SYNTAX("T001"),
  /** A string in a tree file does not end on its line. */
  TREE_UNTERMINATED_STRING("T002"),
  /** Two nodes of a tree share a name. */
  TREE_DUPLICATE_NODE("T003"),
  /** An arrow or a merge names a node the tree does not declare. */
  TREE_UNKNOWN_NODE("T004"),
  /** A node uses an atom the library does not have; the message suggests the nearest name. */
  TREE_UNKNOWN_ATOM("T005"),
  /** An arrow or pin names a port its node's atom does not have; the message lists the ports. */
  TREE_UNKNOWN_PORT("T006"),
  /** The arrows of a tree make a cycle (a node's arrow to itself is one). */
  TREE_CYCLE("T007"),
  /** A tree has no single output node: none, or several with no outgoing arrows. */
  TREE_NO_OUTPUT("T008"),
  /** A tree file holds no statements. */
  TREE_EMPTY("T009"),
  /** A node does not lead to the output node, so nothing it computes would be used. */
  TREE_UNREACHABLE("T010"),
  /**
   * A statement that may appear once (the shader's name, the output) appears twice, or two imports
   * share a prefix.
   */
  TREE_DUPLICATE_STATEMENT("T011"),
  /** Retired: no phase reports it now; kept so that no later code takes its meaning. */
  TREE_COERCION_NODE("T012"),
  /** A tree's imports make a cycle. */
  TREE_IMPORT_CYCLE("T013"),
  /** An imported file does not exist. */
  TREE_IMPORT_MISSING("T014"),
  /** Merged nodes use different atoms, so they cannot be one node. */
  TREE_MERGE_MISMATCH("T015"),

  /** A pinned port cannot be satisfied: no output of the named node fits it. */
  WEAVE_PIN_UNSATISFIED("W001"),
  /** The output node makes nothing that converts to a pixel color. */
  WEAVE_NO_COLOR("W002"),
  /**
   * A warning: a param is fed by no parent output or default global, so it becomes a new uniform.
   */
  WEAVE_NEW_UNIFORM("W003"),
  /** Retired: no phase reports it now; kept so that no later code takes its meaning. */
  WEAVE_UNKNOWN_PROFILE("W004"),
  /** Nothing feeds a param, and its type has no GLSL storage, so it cannot become a new uniform. */
  WEAVE_UNLINKABLE("W005"),
  /** A fragment-stage varying has no vertex-stage atom that returns it. */
  WEAVE_NO_PROVIDER("W006"),
  /** A vertex atom reads an attribute the mesh layout does not have. */
  WEAVE_NO_ATTRIBUTE("W007"),

  /**
   * A woven shader fails glslangValidator or the render harness; the weaver promised legal code, so
   * this is internal.
   */
  VALIDATION_REJECTED("V001", Category.INTERNAL),
  /** A required external tool, glslangValidator or the render harness, is missing. */
  VALIDATION_TOOL_MISSING("V002", Category.TOOL_MISSING),

  /** A scene statement does not parse; the message says what was expected. */
  SCENE_SYNTAX("S001"),
  /** A scene holds a statement the scene format does not know. */
  SCENE_UNKNOWN_STATEMENT("S002"),
  /** A scene names an unknown mesh or texture kind. */
  SCENE_UNKNOWN_KIND("S003"),
  /** A scene statement gives a parameter its kind does not have. */
  SCENE_UNKNOWN_PARAMETER("S004"),
  /** A scene value (a number, a size, a {@code unitary} transform) is out of range or malformed. */
  SCENE_BAD_VALUE("S005"),
  /** A scene gives the same name, statement or unitary transform twice. */
  SCENE_DUPLICATE("S006"),
  /** A scene has no {@code mesh} statement. */
  SCENE_NO_MESH("S007"),
  /** A uniform names a texture the scene does not declare. */
  SCENE_UNKNOWN_TEXTURE("S008"),
  /** A scene's image texture is not an image javax.imageio can read. */
  SCENE_IMAGE_UNREADABLE("S009"),
  /** A warning: a uniform the scene does not give is set to its documented default. */
  SCENE_DEFAULTED("S010"),
  /** A warning: the scene gives a uniform no shader reads. */
  SCENE_UNUSED("S011"),
  /**
   * A value does not fit what reads it: a uniform's size, a 2D texture where a cube map is needed
   * or the reverse, a fragment input's type against its vertex output.
   */
  SCENE_TYPE_MISMATCH("S012"),
  /** The render inputs cannot be written to the harness's folder. */
  SCENE_WRITE_FAILED("S013"),
  /**
   * A tool a render needs beyond the weave (glslang for the shadow pre-pass) is missing or failed.
   */
  SCENE_TOOL_MISSING("S014", Category.TOOL_MISSING),

  /**
   * A global or port takes a name that must stay free: a GLSL reserved word, or a routine or struct
   * of the library.
   */
  ATOM_RESERVED_NAME("A016"),
  /** An atom's name holds a control character or names a GLSL keyword. */
  ATOM_BAD_NAME("A017"),
  /** A fragment atom reads a mesh attribute, which only the vertex stage has. */
  ATOM_WRONG_STAGE("A018"),
  /**
   * A coercion atom is marked {@code @unscoped}; a coercion is woven in wherever needed, so it
   * cannot be.
   */
  ATOM_BAD_UNSCOPED("A019"),

  /** A tree string holds a control character, which woven comments would carry. */
  TREE_UNSAFE_TEXT("T016"),
  /**
   * Two nodes use one {@code @unscoped} atom, whose locals, in {@code main}'s scope, would be
   * declared twice.
   */
  TREE_UNSCOPED_TWICE("T017"),
  /** A fragment tree uses a vertex-stage atom, or the reverse. */
  TREE_WRONG_STAGE("T018"),
  /** One param of a node is pinned twice. */
  TREE_PINNED_TWICE("T019"),
  /** An import leaves the folders the import policy allows. */
  TREE_IMPORT_DENIED("T020"),

  /** A file is larger than {@link Limits} allows. */
  LIMIT_FILE_SIZE("L001"),
  /** A line is longer than {@link Limits} allows. */
  LIMIT_LINE_LENGTH("L002"),
  /** A tree has more nodes than {@link Limits} allows. */
  LIMIT_NODES("L003"),
  /** A tree has more arrows than {@link Limits} allows. */
  LIMIT_ARROWS("L004"),
  /** Imports nest deeper than {@link Limits} allows. */
  LIMIT_IMPORT_DEPTH("L005"),
  /** A tree imports more files than {@link Limits} allows. */
  LIMIT_IMPORTED_FILES("L006"),
  /** More diagnostics than {@link Limits} allows: the rest are counted, not printed. */
  LIMIT_DIAGNOSTICS("L007"),
  /** A tree has more features, or a longer feature name, than {@link Limits} allows. */
  LIMIT_FEATURES("L008"),
  /** A woven shader would be larger than {@link Limits} allows. */
  LIMIT_WOVEN_SIZE("L009"),

  /** An output file would overwrite an input: the tree, an import or an atom file. */
  USAGE_OUTPUT_IS_INPUT("U001", Category.BAD_USAGE),
  /** Two outputs name the same file. */
  USAGE_SAME_OUTPUT("U002", Category.BAD_USAGE),
  /** An output cannot be written: a folder, or a path with no folder. */
  USAGE_CANNOT_WRITE("U003", Category.BAD_USAGE),
  /** A {@code --variant} names a variant no atom of the library has. */
  USAGE_UNKNOWN_VARIANT("U004", Category.BAD_USAGE),
  /** A node preview ({@code weaver render --node}) names no node of the tree. */
  USAGE_UNKNOWN_NODE("U005", Category.BAD_USAGE),

  /** The weaver's own state is wrong: a bug, reported with its own exit code. */
  INTERNAL_ERROR("I001", Category.INTERNAL),

  /** A node's binding names no global of its atom, or binds it to a name or constant it cannot. */
  TREE_BAD_BINDING("T021"),

  /**
   * Ambiguity (AST paper, section 7.2): a warning with the pinned arrow or binding that says the
   * intent, an error under {@code --strict}. A link decided only by arrow or declaration order.
   */
  WEAVE_ORDER_DECIDED("W008", true),
  /** A parent none of whose outputs the node reads (the computation is left out). */
  WEAVE_UNUSED_PARENT("W009", true),
  /** One output feeding two inputs of one node through unpinned arrows. */
  WEAVE_SHARED_OUTPUT("W010", true),
  /** A default global (a uniform) feeding several nodes of one atom. */
  WEAVE_SHARED_DEFAULT("W011", true),
  /** A pin that another arrow between the same nodes overrides. */
  WEAVE_PIN_OVERRIDDEN("W012", true);

  /**
   * Who must act on an error: the author of a tree, atom or scene file (bad input), whoever typed
   * the command (bad usage), the weaver's maintainers (internal: the weaver's own output or state
   * is wrong), or whoever installs tools (a required external tool is missing).
   */
  public enum Category {
    /** The author of a tree, atom or scene file must fix it (exit 1). */
    BAD_INPUT,
    /** Whoever typed the command must change it (exit 2). */
    BAD_USAGE,
    /** The weaver's maintainers must fix it: the weaver's own output or state is wrong (exit 3). */
    INTERNAL,
    /** Whoever installs tools must install one (exit 4). */
    TOOL_MISSING
  }

  private final String code;
  private final Category category;
  private final boolean ambiguity;

  DiagnosticCode(String code) {
    this(code, Category.BAD_INPUT);
  }

  DiagnosticCode(String code, boolean ambiguity) {
    this.code = code;
    this.category = Category.BAD_INPUT;
    this.ambiguity = ambiguity;
  }

  DiagnosticCode(String code, Category category) {
    this.code = code;
    this.category = category;
    this.ambiguity = false;
  }

  /**
   * True for the ambiguity warnings (a link the tree leaves implicit), which {@code --strict} makes
   * errors.
   *
   * @return whether this is an ambiguity warning
   */
  public boolean isAmbiguity() {
    return ambiguity;
  }

  /** {@return the stable code printed in brackets, such as {@code T005}} */
  public String code() {
    return code;
  }

  /** {@return who must act on this code's errors, which decides the exit code} */
  public Category category() {
    return category;
  }
}
