package org.shadeweaver.atoms;

import org.shadeweaver.source.CommentText;
import org.shadeweaver.source.Position;
import org.shadeweaver.types.SemanticType;

/**
 * An immutable global an atom reads: a uniform, a varying or a mesh attribute. The doc is kept as
 * {@link CommentText#escape} makes it, since it is written into comments of woven shaders.
 */
public record Global(
    String name, GlobalKind kind, SemanticType type, String doc, Position position) {
  public Global {
    if (name == null || kind == null || type == null || position == null) {
      throw new IllegalArgumentException();
    }
    doc = CommentText.escape(doc);
  }
}
