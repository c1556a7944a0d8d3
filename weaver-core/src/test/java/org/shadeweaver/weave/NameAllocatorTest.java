package org.shadeweaver.weave;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.shadeweaver.emit.Profile;

/** Every suggestion, however reserved, gets a free name at once. */
class NameAllocatorTest {
  private final NameAllocator names = new NameAllocator(Profile.VULKAN.reservedWords());

  @Test
  void reservedStemsBecomeFreeOnes() {
    assertTimeoutPreemptively(
        Duration.ofSeconds(5),
        () -> {
          assertEquals("vgl_in_3", names.newName("gl_in", "3", true, Set.of()));
          assertEquals("vgl_3", names.newName("gl_", "3", true, Set.of()));
          assertEquals("vgl_4", names.newName("gl", "4", false, Set.of()));
          assertEquals("a_b_3", names.newName("a__b", "3", true, Set.of()));
          assertEquals("_x_4", names.newName("__x", "4", false, Set.of()));
          assertEquals("fragColor_5", names.newName("fragColor", "5", true, Set.of()));
          assertEquals("_6", names.newName("_", "6", false, Set.of()));
          assertEquals("_6_2", names.newName("___", "6", false, Set.of()));
        });
  }

  @Test
  void everyNameHandedOutIsFreeAndUnique() {
    String[] hostile = {"gl_", "gl__", "__", "if", "max", "gl_FragColor", "a___", "_gl_x", "x"};
    Set<String> seen = new java.util.HashSet<>();
    for (int tag = 1; tag < 50; tag++) {
      for (String h : hostile) {
        String n = names.newName(h, String.valueOf(tag), true, Set.of("x_1"));
        assertTrue(seen.add(n), n);
        assertTrue(
            !n.startsWith("gl_")
                && !n.contains("__")
                && !Profile.VULKAN.reservedWords().contains(n),
            n);
      }
    }
  }
}
