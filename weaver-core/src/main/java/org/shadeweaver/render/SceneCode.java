package org.shadeweaver.render;

import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.Severity;

/**
 * The diagnostics of scene files and of binding a scene to shaders, codes {@code S001} on.
 *
 * <p>These belong in {@link DiagnosticCode} (group S, scenes). Until they are there, a diagnostic
 * is reported under a stand-in code of that enum with the real code leading its message
 * ({@code [S003] unknown mesh kind 'cone'}). {@link #report} looks each constant up in
 * {@link DiagnosticCode} by name first, so moving them is one edit: paste the constants below into
 * {@link DiagnosticCode}, and every scene diagnostic carries its own code from then on.
 */
public enum SceneCode {
  SCENE_SYNTAX("S001", DiagnosticCode.TREE_SYNTAX),
  SCENE_UNKNOWN_STATEMENT("S002", DiagnosticCode.TREE_SYNTAX),
  SCENE_UNKNOWN_KIND("S003", DiagnosticCode.TREE_SYNTAX),
  SCENE_UNKNOWN_PARAMETER("S004", DiagnosticCode.TREE_SYNTAX),
  SCENE_BAD_VALUE("S005", DiagnosticCode.TREE_SYNTAX),
  SCENE_DUPLICATE("S006", DiagnosticCode.TREE_DUPLICATE_STATEMENT),
  SCENE_NO_MESH("S007", DiagnosticCode.TREE_EMPTY),
  SCENE_UNKNOWN_TEXTURE("S008", DiagnosticCode.TREE_UNKNOWN_NODE),
  SCENE_IMAGE_UNREADABLE("S009", DiagnosticCode.FILE_UNREADABLE),
  SCENE_DEFAULTED("S010", DiagnosticCode.WEAVE_NEW_UNIFORM),
  SCENE_UNUSED("S011", DiagnosticCode.WEAVE_NEW_UNIFORM),
  SCENE_TYPE_MISMATCH("S012", DiagnosticCode.WEAVE_UNLINKABLE),
  SCENE_WRITE_FAILED("S013", DiagnosticCode.FILE_UNREADABLE),
  SCENE_TOOL_MISSING("S014", DiagnosticCode.VALIDATION_TOOL_MISSING);

  private final String code;
  private final DiagnosticCode standIn;

  SceneCode(String code, DiagnosticCode standIn) {
    this.code = code;
    this.standIn = standIn;
  }

  public String code() {
    return code;
  }

  /** Reports under the {@link DiagnosticCode} of the same name, else under the stand-in. */
  public void report(Diagnostics diagnostics, Severity severity, Position position, String message) {
    DiagnosticCode own = own();
    if (own != null) {
      diagnostics.add(severity, own, position, message);
    } else {
      diagnostics.add(severity, standIn, position, "[" + code + "] " + message);
    }
  }

  public void error(Diagnostics diagnostics, Position position, String message) {
    report(diagnostics, Severity.ERROR, position, message);
  }

  public void warning(Diagnostics diagnostics, Position position, String message) {
    report(diagnostics, Severity.WARNING, position, message);
  }

  /** The scene code of a reported diagnostic, from its code or its message prefix, else null. */
  public static String codeOf(org.shadeweaver.source.Diagnostic diagnostic) {
    String c = diagnostic.code().code();
    if (c.startsWith("S")) return c;
    String m = diagnostic.message();
    if (m.startsWith("[S") && m.indexOf(']') == 5) return m.substring(1, 5);
    return null;
  }

  private DiagnosticCode own() {
    try {
      return DiagnosticCode.valueOf(name());
    } catch (IllegalArgumentException e) {
      return null;
    }
  }
}
