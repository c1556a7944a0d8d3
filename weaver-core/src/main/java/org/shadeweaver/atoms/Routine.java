package org.shadeweaver.atoms;

import java.util.List;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.SourceLine;

/**
 * A global function or struct shared by atoms ({@code STARTROUTINE}/{@code STARTSTRUCT}), emitted
 * once when a woven atom uses it. A routine may itself use other routines and structs.
 *
 * @param bodySource where each line of {@code body} is in its file, one entry a line
 */
public record Routine(
    String name,
    boolean isStruct,
    String body,
    List<SourceLine> bodySource,
    List<String> routines,
    List<String> structs,
    Position position) {
  public Routine {
    bodySource = List.copyOf(bodySource);
    routines = List.copyOf(routines);
    structs = List.copyOf(structs);
  }
}
