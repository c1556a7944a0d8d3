package org.shadeweaver;

import java.util.List;
import org.shadeweaver.emit.ShaderInterface;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.weave.WovenProgram;

/**
 * The outcome of weaving: the GLSL text and the shader's interface when it succeeded, and every
 * diagnostic (errors and warnings) either way.
 *
 * @param glsl the shader, or null when an error stopped weaving
 * @param program the woven program the text was written from, or null
 */
public record WeaveResult(String glsl, ShaderInterface shaderInterface, WovenProgram program,
    List<Diagnostic> diagnostics) {
  public WeaveResult {
    diagnostics = List.copyOf(diagnostics);
  }

  public boolean succeeded() {
    return glsl != null && diagnostics.stream().noneMatch(Diagnostic::isError);
  }

  public List<Diagnostic> errors() {
    return diagnostics.stream().filter(Diagnostic::isError).toList();
  }
}
