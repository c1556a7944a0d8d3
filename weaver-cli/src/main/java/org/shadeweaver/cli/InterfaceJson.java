package org.shadeweaver.cli;

import static org.shadeweaver.render.JsonLines.field;
import static org.shadeweaver.render.JsonLines.inline;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.TreeSet;
import org.shadeweaver.emit.ShaderInterface;
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.render.JsonLines;
import org.shadeweaver.space.Cost;
import org.shadeweaver.space.SpaceChoice;

/**
 * A shader's interface as JSON ({@code weaver weave --interface}), through Jackson; weaver-core
 * returns the {@link ShaderInterface} record and knows no JSON. The layout is the one tools have
 * read since the start: one top-level key a line, one variable a line, everything else on the line
 * of its key, keys in a fixed order.
 */
final class InterfaceJson {
  private InterfaceJson() {}

  /** The interface as JSON text with a final newline. */
  static String write(ShaderInterface i) {
    List<String> top = new ArrayList<>();
    top.add(field("profile", i.profile()));
    top.add(field("stage", i.stage()));
    top.add(field("uniformBlockSize", i.uniformBlockSize()));
    StringBuilder variables = new StringBuilder(inline("variables")).append(": [");
    for (int k = 0; k < i.variables().size(); k++) {
      variables
          .append(k == 0 ? "\n    " : ",\n    ")
          .append(inline(variable(i.variables().get(k))));
    }
    variables.append(i.variables().isEmpty() ? "]" : "\n  ]");
    top.add(variables.toString());
    if (!i.derived().isEmpty()) top.add(field("derived", strings(i.derived())));
    if (!i.hostInputs().isEmpty()) top.add(field("hostInputs", strings(i.hostInputs())));
    SpaceChoice choice = i.spaceChoice();
    if (choice != null) {
      top.add(field("spaces", strings(new TreeMap<>(choice.spaces()))));
      top.add(field("cost", cost(choice.cost())));
      if (choice.runnerUpCost() != null)
        top.add(field("runnerUpCost", cost(choice.runnerUpCost())));
      ArrayNode assumptions = JsonLines.array();
      for (String a : new TreeSet<>(choice.assumptions())) assumptions.add(a);
      top.add(field("unitaryAssumptions", assumptions));
    }
    return "{\n  " + String.join(",\n  ", top) + "\n}\n";
  }

  private static ObjectNode variable(ShaderVariable v) {
    ObjectNode o = JsonLines.object();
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
    ObjectNode o = JsonLines.object();
    map.forEach(o::put);
    return o;
  }

  private static ObjectNode cost(Cost c) {
    ObjectNode o = JsonLines.object();
    o.put("pixel", c.pixel());
    o.put("vertex", c.vertex());
    o.put("model", c.model());
    return o;
  }
}
