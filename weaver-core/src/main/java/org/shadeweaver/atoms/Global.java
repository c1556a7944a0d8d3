package org.shadeweaver.atoms;

import org.shadeweaver.source.CommentText;
import org.shadeweaver.source.Position;
import org.shadeweaver.types.SemanticType;

/**
 * An immutable global an atom reads: a uniform, a varying or a mesh attribute. The doc is kept as
 * {@link CommentText#escape} makes it, since it is written into comments of woven shaders.
 *
 * @param name the global's name, never renamed, so atoms that name it share it
 * @param kind a uniform, a varying or an attribute
 * @param type its semantic type
 * @param doc what it means, written into the woven shader's comments and its interface
 * @param position where it is declared
 */
public record Global(
    String name, GlobalKind kind, SemanticType type, String doc, Position position) {
  /**
   * Checks the global is complete and escapes its doc for comments.
   *
   * @param name the global's name, never renamed, so atoms that name it share it
   * @param kind a uniform, a varying or an attribute
   * @param type its semantic type
   * @param doc what it means, written into the woven shader's comments and its interface
   * @param position where it is declared
   */
  public Global {
    if (name == null || kind == null || type == null || position == null) {
      throw new IllegalArgumentException();
    }
    doc = CommentText.escape(doc);
  }
}
