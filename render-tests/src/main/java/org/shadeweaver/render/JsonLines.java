package org.shadeweaver.render;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.PrettyPrinter;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;

/**
 * JSON values written by Jackson on one line ({@code {"a": 1, "b": [2, 3]}}), for files whose
 * layout puts one entry a line (the shader interface, the harness interface): Jackson quotes,
 * escapes and formats every value; the caller only decides where lines break.
 */
public final class JsonLines {
  private static final ObjectMapper JSON = new ObjectMapper();

  private JsonLines() {}

  /**
   * A new, empty object (keys keep their insertion order).
   *
   * @return the object
   */
  public static ObjectNode object() {
    return JSON.createObjectNode();
  }

  /**
   * A new, empty array.
   *
   * @return the array
   */
  public static ArrayNode array() {
    return JSON.createArrayNode();
  }

  /**
   * A string, number, boolean, null or JSON tree on one line.
   *
   * @param value the value
   * @return its JSON text
   */
  public static String inline(Object value) {
    try {
      return JSON.writer(new OneLine()).writeValueAsString(value);
    } catch (JsonProcessingException e) {
      throw new IllegalStateException("a JSON tree of strings and numbers always serializes", e);
    }
  }

  /**
   * {@code "name": value}, on one line.
   *
   * @param name the key
   * @param value the value
   * @return the JSON member
   */
  public static String field(String name, Object value) {
    return inline(name) + ": " + inline(value);
  }

  /** Jackson's layout for one line: ": " after a key, ", " between entries, no newlines. */
  private static final class OneLine implements PrettyPrinter {
    @Override
    public void writeRootValueSeparator(JsonGenerator g) {}

    @Override
    public void writeStartObject(JsonGenerator g) throws IOException {
      g.writeRaw('{');
    }

    @Override
    public void writeEndObject(JsonGenerator g, int entries) throws IOException {
      g.writeRaw('}');
    }

    @Override
    public void writeObjectEntrySeparator(JsonGenerator g) throws IOException {
      g.writeRaw(", ");
    }

    @Override
    public void writeObjectFieldValueSeparator(JsonGenerator g) throws IOException {
      g.writeRaw(": ");
    }

    @Override
    public void writeStartArray(JsonGenerator g) throws IOException {
      g.writeRaw('[');
    }

    @Override
    public void writeEndArray(JsonGenerator g, int values) throws IOException {
      g.writeRaw(']');
    }

    @Override
    public void writeArrayValueSeparator(JsonGenerator g) throws IOException {
      g.writeRaw(", ");
    }

    @Override
    public void beforeArrayValues(JsonGenerator g) {}

    @Override
    public void beforeObjectEntries(JsonGenerator g) {}
  }
}
