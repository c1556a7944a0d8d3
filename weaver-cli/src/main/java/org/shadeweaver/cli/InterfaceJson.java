package org.shadeweaver.cli;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.PrettyPrinter;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.TreeSet;
import org.shadeweaver.emit.ShaderInterface;
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.space.Cost;
import org.shadeweaver.space.SpaceChoice;

/**
 * A shader's interface as JSON ({@code weaver weave --interface}), through Jackson; weaver-core
 * returns the {@link ShaderInterface} record and knows no JSON. The layout is the one tools have
 * read since the start: one top-level key a line, one variable a line, everything else on the line
 * of its key, keys in a fixed order.
 */
final class InterfaceJson {
  private static final ObjectMapper JSON = new ObjectMapper();

  private InterfaceJson() {}

  /** The interface as JSON text with a final newline. */
  static String write(ShaderInterface i) {
    List<String> top = new ArrayList<>();
    top.add(field("profile", JSON.getNodeFactory().textNode(i.profile())));
    top.add(field("stage", JSON.getNodeFactory().textNode(i.stage())));
    top.add(field("uniformBlockSize", JSON.getNodeFactory().numberNode(i.uniformBlockSize())));
    StringBuilder variables = new StringBuilder("\"variables\": [");
    for (int k = 0; k < i.variables().size(); k++) {
      variables
          .append(k == 0 ? "\n    " : ",\n    ")
          .append(inline(variable(i.variables().get(k))));
    }
    variables.append(i.variables().isEmpty() ? "]" : "\n  ]");
    top.add(variables.toString());
    if (!i.derived().isEmpty()) top.add(field("derived", strings(i.derived())));
    SpaceChoice choice = i.spaceChoice();
    if (choice != null) {
      top.add(field("spaces", strings(new TreeMap<>(choice.spaces()))));
      top.add(field("cost", cost(choice.cost())));
      if (choice.runnerUpCost() != null)
        top.add(field("runnerUpCost", cost(choice.runnerUpCost())));
      ArrayNode assumptions = JSON.createArrayNode();
      for (String a : new TreeSet<>(choice.assumptions())) assumptions.add(a);
      top.add(field("unitaryAssumptions", assumptions));
    }
    return "{\n  " + String.join(",\n  ", top) + "\n}\n";
  }

  private static ObjectNode variable(ShaderVariable v) {
    ObjectNode o = JSON.createObjectNode();
    o.put("name", v.name());
    o.put("role", v.role().label());
    o.put("semanticType", v.semanticType());
    o.put("glslType", v.glslType());
    o.put("binding", v.binding());
    o.put("location", v.location());
    o.put("offset", v.offset());
    o.put("introduced", v.introduced());
    ArrayNode by = o.putArray("requestedBy");
    for (String r : v.requestedBy()) by.add(r);
    return o;
  }

  private static ObjectNode strings(Map<String, String> map) {
    ObjectNode o = JSON.createObjectNode();
    map.forEach(o::put);
    return o;
  }

  private static ObjectNode cost(Cost c) {
    ObjectNode o = JSON.createObjectNode();
    o.put("pixel", c.pixel());
    o.put("vertex", c.vertex());
    o.put("model", c.model());
    return o;
  }

  private static String field(String name, Object value) {
    return inline(JSON.getNodeFactory().textNode(name)) + ": " + inline(value);
  }

  /** A value on one line: {@code {"a": 1, "b": [2, 3]}}. */
  private static String inline(Object value) {
    try {
      return JSON.writer(new OneLine()).writeValueAsString(value);
    } catch (JsonProcessingException e) {
      throw new IllegalStateException("a JSON tree of strings and numbers always serializes", e);
    }
  }

  /** Jackson's layout for one line: ": " after a key, ", " between entries, no newlines. */
  private static final class OneLine implements PrettyPrinter {
    @Override
    public void writeRootValueSeparator(JsonGenerator g) throws IOException {}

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
    public void beforeArrayValues(JsonGenerator g) throws IOException {}

    @Override
    public void beforeObjectEntries(JsonGenerator g) throws IOException {}
  }
}
