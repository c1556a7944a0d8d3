package org.shadeweaver.source;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** User text written into a {@code //} comment can neither end it nor continue it. */
class CommentTextTest {
  @Test
  void lineBreaksAndControlsBecomeSpaces() {
    assertEquals("Glass #define max min", CommentText.escape("Glass\r#define max min"));
    assertEquals("a b c d e f", CommentText.escape("a\nb\u0085c\u2028d\u2029e\u000bf"));
    assertEquals("a b", CommentText.escape("a\u001bb"));
    assertEquals("tab\tstays", CommentText.escape("tab\tstays"));
  }

  @Test
  void aTrailingBackslashIsFollowedByAFullStop() {
    assertEquals("ends in \\.", CommentText.escape("ends in \\"));
    assertEquals("ends in \\.", CommentText.escape("ends in \\  \t"));
    assertEquals("line \\.", CommentText.escape("line \\\n"));
    assertEquals("a \\ in the middle", CommentText.escape("a \\ in the middle"));
  }

  @Test
  void safeTextIsReturnedAsItIs() {
    String text = "Looks up the environment in a direction.";
    assertSame(text, CommentText.escape(text));
    assertTrue(CommentText.isSafe(text));
    assertTrue(CommentText.isSafe(""));
    assertEquals("", CommentText.escape(null));
  }

  @Test
  void escapedTextIsAlwaysSafe() {
    String[] hostile = {"\r", "\n\n", "\\", "\\\\", "x\\\r\n", "\u2028\\ ", " \\\t", "\u007f"};
    for (String h : hostile) {
      assertFalse(CommentText.isSafe(h), h);
      assertTrue(CommentText.isSafe(CommentText.escape(h)), h);
    }
  }
}
