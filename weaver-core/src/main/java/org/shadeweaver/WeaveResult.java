package org.shadeweaver;

import java.util.List;
import org.shadeweaver.emit.ShaderInterface;
import org.shadeweaver.program.WovenProgram;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.Severity;
import org.shadeweaver.space.SpaceChoice;

/**
 * The outcome of weaving: the GLSL text and the shader's interface when it succeeded, and every
 * diagnostic (errors and warnings) either way.
 *
 * @param glsl the fragment shader, or null when an error stopped weaving
 * @param program the woven fragment program the text was written from, or null
 * @param vertex the vertex stage, when the request asked for it, else null
 * @param spaces the spaces chosen for space-free nodes and the program's cost, or null
 * @param shaderInterface the fragment shader's interface, or null
 * @param diagnostics every diagnostic, errors and warnings, in the order reported
 */
public record WeaveResult(
    String glsl,
    ShaderInterface shaderInterface,
    WovenProgram program,
    Stage vertex,
    SpaceChoice spaces,
    List<Diagnostic> diagnostics) {
  /**
   * A woven vertex stage: its GLSL, interface and program.
   *
   * @param glsl the vertex shader's text
   * @param shaderInterface its interface
   * @param program the woven vertex program
   */
  public record Stage(String glsl, ShaderInterface shaderInterface, WovenProgram program) {}

  /**
   * A result without GLSL always says why: should a phase fail without reporting an error (a weaver
   * bug), an internal error is added, so a failed weave is never silent.
   *
   * @param glsl the fragment shader, or null
   * @param shaderInterface its interface, or null
   * @param program its woven program, or null
   * @param vertex the vertex stage, or null
   * @param spaces what space inference chose, or null
   * @param diagnostics every diagnostic
   */
  public WeaveResult {
    diagnostics = List.copyOf(diagnostics);
    if (glsl == null && diagnostics.stream().noneMatch(Diagnostic::isError)) {
      List<Diagnostic> all = new java.util.ArrayList<>(diagnostics);
      all.add(
          new Diagnostic(
              Severity.ERROR,
              DiagnosticCode.INTERNAL_ERROR,
              Position.synthetic("weaver"),
              "weaving stopped without reporting why; this is a weaver"
                  + " bug, please report it with the tree and atoms",
              ""));
      diagnostics = List.copyOf(all);
    }
  }

  /** A result from its woven stages; {@code fragment} null when an error stopped weaving. */
  static WeaveResult of(
      Stage fragment, Stage vertex, SpaceChoice spaces, List<Diagnostic> diagnostics) {
    if (fragment == null) return new WeaveResult(null, null, null, null, null, diagnostics);
    return new WeaveResult(
        fragment.glsl(),
        fragment.shaderInterface(),
        fragment.program(),
        vertex,
        spaces,
        diagnostics);
  }

  /** {@return whether weaving produced GLSL and reported no error} */
  public boolean succeeded() {
    return glsl != null && diagnostics.stream().noneMatch(Diagnostic::isError);
  }

  /** {@return the errors alone, in the order reported} */
  public List<Diagnostic> errors() {
    return diagnostics.stream().filter(Diagnostic::isError).toList();
  }
}
