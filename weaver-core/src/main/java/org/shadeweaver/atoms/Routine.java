package org.shadeweaver.atoms;

import java.util.List;
import org.shadeweaver.source.Position;

/**
 * A global function or struct shared by atoms ({@code STARTROUTINE}/{@code STARTSTRUCT}), emitted
 * once when a woven atom uses it. A routine may itself use other routines and structs.
 *
 * @param name the routine's or struct's name, which keeps its name in the woven shader
 * @param isStruct whether it is a struct rather than a function
 * @param body its whole GLSL text
 * @param routines the routines it calls
 * @param structs the structs it uses
 * @param position where its declaration starts
 */
public record Routine(
    String name,
    boolean isStruct,
    String body,
    List<String> routines,
    List<String> structs,
    Position position) {
  /**
   * Copies the lists, so a routine cannot change once the library holds it.
   *
   * @param name the routine's or struct's name, which keeps its name in the woven shader
   * @param isStruct whether it is a struct rather than a function
   * @param body its whole GLSL text
   * @param routines the routines it calls
   * @param structs the structs it uses
   * @param position where its declaration starts
   */
  public Routine {
    routines = List.copyOf(routines);
    structs = List.copyOf(structs);
  }
}
