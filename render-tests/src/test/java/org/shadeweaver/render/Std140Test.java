package org.shadeweaver.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import org.junit.jupiter.api.Test;

class Std140Test {
  @Test
  void shapes() {
    assertEquals(4, Std140.shape("float").size());
    assertEquals(8, Std140.shape("vec2").size());
    assertEquals(8, Std140.shape("vec2").alignment());
    assertEquals(12, Std140.shape("vec3").size());
    assertEquals(16, Std140.shape("vec3").alignment());
    assertEquals(16, Std140.shape("vec4").size());
    assertEquals(48, Std140.shape("mat3").size());
    assertEquals(64, Std140.shape("mat4").size());
    assertEquals(16, Std140.shape("ivec3").alignment());
    assertEquals(null, Std140.shape("sampler2D"));
  }

  @Test
  void valuesLandAtTheirOffsetsColumnMajor() {
    ByteBuffer block = ByteBuffer.allocate(144);
    Std140.put(block, 0, Std140.shape("float"), new double[] {0.25});
    Std140.put(block, 4, Std140.shape("int"), new double[] {-7});
    Std140.put(block, 8, Std140.shape("vec2"), new double[] {1, 2});
    Std140.put(block, 16, Std140.shape("vec3"), new double[] {3, 4, 5});
    Std140.put(block, 28, Std140.shape("bool"), new double[] {1});
    Std140.put(block, 32, Std140.shape("mat3"), new double[] {1, 2, 3, 4, 5, 6, 7, 8, 9});
    Std140.put(
        block,
        80,
        Std140.shape("mat4"),
        new double[] {10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25});
    ByteBuffer b = block.order(ByteOrder.LITTLE_ENDIAN);
    assertEquals(0.25f, b.getFloat(0));
    assertEquals(-7, b.getInt(4));
    assertEquals(2f, b.getFloat(12));
    assertEquals(5f, b.getFloat(24));
    assertEquals(1, b.getInt(28));
    // mat3: three columns, each padded to a vec4.
    assertEquals(1f, b.getFloat(32));
    assertEquals(3f, b.getFloat(40));
    assertEquals(0f, b.getFloat(44));
    assertEquals(4f, b.getFloat(48));
    assertEquals(7f, b.getFloat(64));
    assertEquals(9f, b.getFloat(72));
    assertEquals(10f, b.getFloat(80));
    assertEquals(14f, b.getFloat(96));
    assertEquals(25f, b.getFloat(140));
    assertEquals(0x3e800000, Integer.reverseBytes(block.order(ByteOrder.BIG_ENDIAN).getInt(0)));
  }

  @Test
  void misalignedOrOverflowingOffsetsAreBugs() {
    ByteBuffer block = ByteBuffer.allocate(64);
    assertThrows(
        IllegalStateException.class,
        () -> Std140.put(block, 4, Std140.shape("vec3"), new double[] {1, 2, 3}));
    assertThrows(
        IllegalStateException.class,
        () -> Std140.put(block, 16, Std140.shape("mat4"), new double[16]));
    assertThrows(
        IllegalStateException.class,
        () -> Std140.put(block, 0, Std140.shape("vec4"), new double[3]));
  }
}
