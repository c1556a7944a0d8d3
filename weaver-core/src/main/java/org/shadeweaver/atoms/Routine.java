package org.shadeweaver.atoms;

import java.util.List;
import org.shadeweaver.source.Position;

/**
 * A global function or struct shared by atoms ({@code STARTROUTINE}/{@code STARTSTRUCT}), emitted
 * once when a woven atom uses it. A routine may itself use other routines and structs.
 */
public record Routine(
    String name,
    boolean isStruct,
    String body,
    List<String> routines,
    List<String> structs,
    Position position) {
  public Routine {
    routines = List.copyOf(routines);
    structs = List.copyOf(structs);
  }
}
