package org.shadeweaver.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;

import java.io.DataInputStream;
import java.io.IOException;
import java.io.InputStream;
import org.junit.jupiter.api.Test;

/**
 * The CLI runs picocli compiled from its sources jar for Java 17 (weaver-cli/pom.xml), not the
 * published jar's Java 5 classes, which the launcher's class-data archive cannot hold.
 */
class PicocliClassesTest {
  @Test
  void picocliIsCompiledForJava17() throws IOException {
    try (InputStream in = picocli.CommandLine.class.getResourceAsStream("CommandLine.class")) {
      assertNotNull(in, "picocli/CommandLine.class on the class path");
      DataInputStream data = new DataInputStream(in);
      assertEquals(0xCAFEBABE, data.readInt(), "a class file");
      data.readUnsignedShort(); // minor version
      assertEquals(61, data.readUnsignedShort(), "class-file major version (61: Java 17)");
    }
  }
}
