package org.shadeweaver.source;

/**
 * Every diagnostic the weaver reports, with a stable code grouped by phase: F files, Y types, A
 * atoms, T trees, W weaving, V validation, S scenes, L limits, U command-line usage, I the weaver's
 * own faults. Codes never change meaning; new ones are appended. Each code has a {@link Category},
 * which says who must act on its errors; the command line's exit code comes from it.
 */
public enum DiagnosticCode {
  FILE_UNREADABLE("F001"),
  FILE_NOT_TEXT("F002"),
  FILE_EMPTY("F003"),

  TYPE_UNKNOWN_KIND("Y001"),
  TYPE_UNKNOWN_CODE("Y002"),
  TYPE_AXIS_TWICE("Y003"),
  TYPE_ALIAS("Y004"),
  TYPE_REGISTRY_SYNTAX("Y005"),
  TYPE_BAD_VARIABLE("Y006"),

  ATOM_UNTERMINATED("A001"),
  ATOM_MISMATCHED_END("A002"),
  ATOM_UNKNOWN_DIRECTIVE("A003"),
  ATOM_BAD_DECLARATION("A004"),
  ATOM_DUPLICATE("A005"),
  ATOM_DUPLICATE_PORT("A006"),
  ATOM_GLOBAL_CONFLICT("A007"),
  ATOM_BAD_COERCION("A008"),
  ATOM_UNKNOWN_ROUTINE("A009"),
  ATOM_UNKNOWN_STRUCT("A010"),
  ATOM_UNKNOWN_DEFAULT("A011"),
  ATOM_OUTSIDE_BLOCK("A012"),
  ATOM_NO_STORAGE("A013"),
  ATOM_OPAQUE_RETURN("A014"),
  ATOM_NESTED_BLOCK("A015"),

  TREE_SYNTAX("T001"),
  TREE_UNTERMINATED_STRING("T002"),
  TREE_DUPLICATE_NODE("T003"),
  TREE_UNKNOWN_NODE("T004"),
  TREE_UNKNOWN_ATOM("T005"),
  TREE_UNKNOWN_PORT("T006"),
  TREE_CYCLE("T007"),
  TREE_NO_OUTPUT("T008"),
  TREE_EMPTY("T009"),
  TREE_UNREACHABLE("T010"),
  TREE_DUPLICATE_STATEMENT("T011"),
  TREE_COERCION_NODE("T012"),
  TREE_IMPORT_CYCLE("T013"),
  TREE_IMPORT_MISSING("T014"),
  TREE_MERGE_MISMATCH("T015"),

  WEAVE_PIN_UNSATISFIED("W001"),
  WEAVE_NO_COLOR("W002"),
  WEAVE_NEW_UNIFORM("W003"),
  WEAVE_UNKNOWN_PROFILE("W004"),
  WEAVE_UNLINKABLE("W005"),
  WEAVE_NO_PROVIDER("W006"),
  WEAVE_NO_ATTRIBUTE("W007"),

  VALIDATION_REJECTED("V001", Category.INTERNAL),
  VALIDATION_TOOL_MISSING("V002", Category.TOOL_MISSING),

  SCENE_SYNTAX("S001"),
  SCENE_UNKNOWN_STATEMENT("S002"),
  SCENE_UNKNOWN_KIND("S003"),
  SCENE_UNKNOWN_PARAMETER("S004"),
  SCENE_BAD_VALUE("S005"),
  SCENE_DUPLICATE("S006"),
  SCENE_NO_MESH("S007"),
  SCENE_UNKNOWN_TEXTURE("S008"),
  SCENE_IMAGE_UNREADABLE("S009"),
  SCENE_DEFAULTED("S010"),
  SCENE_UNUSED("S011"),
  SCENE_TYPE_MISMATCH("S012"),
  SCENE_WRITE_FAILED("S013"),
  SCENE_TOOL_MISSING("S014", Category.TOOL_MISSING),

  ATOM_RESERVED_NAME("A016"),
  ATOM_BAD_NAME("A017"),
  ATOM_WRONG_STAGE("A018"),
  ATOM_BAD_UNSCOPED("A019"),
  ATOM_BODY_REJECTED("A020"),
  ATOM_BODY_UNBALANCED("A021"),

  TREE_UNSAFE_TEXT("T016"),
  TREE_UNSCOPED_TWICE("T017"),
  TREE_WRONG_STAGE("T018"),
  TREE_PINNED_TWICE("T019"),
  TREE_IMPORT_DENIED("T020"),

  LIMIT_FILE_SIZE("L001"),
  LIMIT_LINE_LENGTH("L002"),
  LIMIT_NODES("L003"),
  LIMIT_ARROWS("L004"),
  LIMIT_IMPORT_DEPTH("L005"),
  LIMIT_IMPORTED_FILES("L006"),
  LIMIT_DIAGNOSTICS("L007"),
  LIMIT_FEATURES("L008"),
  LIMIT_WOVEN_SIZE("L009"),

  USAGE_OUTPUT_IS_INPUT("U001", Category.BAD_USAGE),
  USAGE_SAME_OUTPUT("U002", Category.BAD_USAGE),
  USAGE_CANNOT_WRITE("U003", Category.BAD_USAGE),
  USAGE_UNKNOWN_VARIANT("U004", Category.BAD_USAGE),

  INTERNAL_ERROR("I001", Category.INTERNAL);

  /**
   * Who must act on an error: the author of a tree, atom or scene file (bad input), whoever typed
   * the command (bad usage), the weaver's maintainers (internal: the weaver's own output or state
   * is wrong), or whoever installs tools (a required external tool is missing).
   */
  public enum Category {
    BAD_INPUT,
    BAD_USAGE,
    INTERNAL,
    TOOL_MISSING
  }

  private final String code;
  private final Category category;

  DiagnosticCode(String code) {
    this(code, Category.BAD_INPUT);
  }

  DiagnosticCode(String code, Category category) {
    this.code = code;
    this.category = category;
  }

  public String code() {
    return code;
  }

  public Category category() {
    return category;
  }
}
