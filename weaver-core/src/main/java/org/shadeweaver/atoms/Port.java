package org.shadeweaver.atoms;

import org.shadeweaver.source.CommentText;
import org.shadeweaver.source.Position;
import org.shadeweaver.types.SemanticType;

/**
 * A param or return of an atom: {@code @param name:TYPE [= global] [doc]}. The doc is kept as
 * {@link CommentText#escape} makes it, since it is written into comments of woven shaders.
 *
 * @param name the port's name, as arrows and pins name it
 * @param type the semantic type a link must match, after coercions
 * @param defaultGlobal for a param, the global it reads when no parent feeds it, or null
 * @param doc what the port means, written into the woven shader's comments
 * @param position where the port is declared
 */
public record Port(
    String name, SemanticType type, String defaultGlobal, String doc, Position position) {
  /**
   * Checks the port is complete and escapes its doc for comments.
   *
   * @param name the port's name, as arrows and pins name it
   * @param type the semantic type a link must match, after coercions
   * @param defaultGlobal for a param, the global it reads when no parent feeds it, or null
   * @param doc what the port means, written into the woven shader's comments
   * @param position where the port is declared
   */
  public Port {
    if (name == null || type == null || position == null) throw new IllegalArgumentException();
    doc = CommentText.escape(doc);
  }
}
