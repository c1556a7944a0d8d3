package org.shadeweaver.atoms;

import org.shadeweaver.source.CommentText;
import org.shadeweaver.source.Position;
import org.shadeweaver.types.SemanticType;

/**
 * A param or return of an atom: {@code @param name:TYPE [= global] [doc]}. The doc is kept as
 * {@link CommentText#escape} makes it, since it is written into comments of woven shaders.
 */
public record Port(
    String name, SemanticType type, String defaultGlobal, String doc, Position position) {
  public Port {
    if (name == null || type == null || position == null) throw new IllegalArgumentException();
    doc = CommentText.escape(doc);
  }
}
