package org.shadeweaver.atoms;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

class IdentifiersTest {
  @Test
  void membersSwizzlesLongerNamesCommentsAndNumbersAreLeftAlone() {
    String body = "x = v.x + xOffset * x_1 + v . x + 1.0e-3x; // x stays\n/* x too */ y = x;";
    String renamed = Identifiers.rename(body, Map.of("x", "x_7"));
    assertEquals(
        "x_7 = v.x + xOffset * x_1 + v . x + 1.0e-3x; // x stays\n/* x too */ y = x_7;", renamed);
  }

  @Test
  void findsVariablePositionIdentifiersInOrder() {
    assertEquals(
        List.of("color", "texture2D", "map", "uv", "vec2"),
        List.copyOf(Identifiers.in("color = texture2D(map, uv.st) * vec2(0.5).x; // note")));
  }

  @Test
  void hexAndSuffixedNumbersAreNotIdentifiers() {
    assertEquals(List.of("a"), List.copyOf(Identifiers.in("a = 0x1Fu + 2.5f + .5e+2;")));
  }

  @Test
  void aCommentEndingInAFullStopMakesNoMemberOfTheNextLinesName() {
    // Found by the random-tree property: a body line after "// ... (see 2b)." kept its output
    // name un-renamed, which glslang rejected (and which would have read another variable had
    // one of the old name existed). A '.' in a comment is no member access.
    String body = "// set first (docs, 2b).\nx = 1.0;\n/* end. */ x = v.x;\ny = v.\n  x;";
    assertEquals(
        "// set first (docs, 2b).\nx_7 = 1.0;\n/* end. */ x_7 = v.x;\ny = v.\n  x;",
        Identifiers.rename(body, Map.of("x", "x_7")));
  }
}
