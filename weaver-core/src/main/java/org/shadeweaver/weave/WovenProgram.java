package org.shadeweaver.weave;

import java.util.List;
import org.shadeweaver.atoms.Routine;
import org.shadeweaver.atoms.Stage;

/**
 * A woven stage before it becomes text: nodes in emission order (each coercion after the value
 * it coerces, the terminal last), the globals they read in first-use order, the varyings a vertex
 * stage writes, and the routines and structs they need, dependencies first. Every value knows its
 * frequency and every node its stage, so later passes (space inference, stage splitting) work on
 * this rather than on text.
 */
public record WovenProgram(String shaderName, String treePath, Stage stage,
    List<ProgramNode> nodes, List<Value> globals, List<Value> outputs, List<Routine> routines) {
  public WovenProgram {
    nodes = List.copyOf(nodes);
    globals = List.copyOf(globals);
    outputs = List.copyOf(outputs);
    routines = List.copyOf(routines);
  }

  /** The terminal's input: the value written to the stage output. */
  public Value color() {
    ProgramNode terminal = nodes.get(nodes.size() - 1);
    return terminal.links().get(0).value();
  }
}
