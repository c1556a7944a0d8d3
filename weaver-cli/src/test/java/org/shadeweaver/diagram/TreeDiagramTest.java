package org.shadeweaver.diagram;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.xml.parsers.DocumentBuilderFactory;
import org.junit.jupiter.api.Test;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.program.WovenNode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.tree.ShadeTree;
import org.shadeweaver.tree.TreeNode;
import org.shadeweaver.tree.TreeParser;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;

/** The diagram's content, checked on the SVG text: nodes, outlines, coercions, determinism. */
class TreeDiagramTest {
  static final Path BUMPY_GLASS = Path.of("../examples/bumpy-glass/bumpy-glass.tree");
  private static final Weaver WEAVER = new Weaver(AtomLibrary.standard().library());

  /** A tree file parsed and woven, as {@code weaver diagram} does it. */
  record Woven(ShadeTree tree, WeaveResult result) {
    static Woven of(Path file) {
      Diagnostics d = new Diagnostics();
      ShadeTree tree = new TreeParser(d).parse(SourceFile.read(file, d));
      assertTrue(d.list().isEmpty(), d.list().toString());
      WeaveResult result = WEAVER.weave(WeaveRequest.of(tree));
      assertTrue(result.succeeded(), result.diagnostics().toString());
      return new Woven(tree, result);
    }

    TreeDiagram diagram() {
      return TreeDiagram.of(tree, result.program());
    }
  }

  @Test
  void everyTreeNodeIsABoxWithItsIdAndAtom() throws Exception {
    Woven glass = Woven.of(BUMPY_GLASS);
    Document svg = parse(glass.diagram().svg(TreeDiagram.View.ABSTRACT));
    List<Element> nodes = byClass(svg, "g", "node");
    assertEquals(glass.tree().nodes().size(), nodes.size());
    for (TreeNode n : glass.tree().nodes()) {
      Element box = withAttribute(nodes, "data-key", "n:" + n.id());
      assertNotNull(box, n.id());
      assertEquals(List.of(n.id(), n.atom()), texts(box));
    }
    assertEquals(List.of(), byClass(svg, "g", "coercion"), "no coercions in the abstract view");
  }

  @Test
  void fresnelIsInsideBothOfItsFeaturesOutlinesAtDifferentOffsets() throws Exception {
    Woven glass = Woven.of(BUMPY_GLASS);
    String text = glass.diagram().svg(TreeDiagram.View.ABSTRACT);
    Document svg = parse(text);
    List<Element> outlines = byClass(svg, "rect", "feature-outline");
    assertEquals(
        List.of("Parallax mapping", "Reflection", "Refraction"),
        outlines.stream().map(e -> e.getAttribute("data-feature")).toList());
    assertEquals(
        List.of("6", "10", "14"),
        outlines.stream().map(e -> e.getAttribute("data-offset")).toList());
    // The paper's method: each feature's mask holds its nodes grown by f (white) and by f - 2
    // (black, the cleared interior); Fresnel is in the Reflection and Refraction masks.
    Element fresnel = withAttribute(byClass(svg, "g", "node"), "data-key", "n:reflection.fresnel");
    Element box = (Element) fresnel.getElementsByTagName("rect").item(0);
    int x = Integer.parseInt(box.getAttribute("x"));
    int y = Integer.parseInt(box.getAttribute("y"));
    for (int f : new int[] {1, 2}) {
      int offset = FeatureOutlines.offset(f);
      Element mask = byId(svg, "abstract-feature-" + f);
      assertTrue(hasRectAt(mask, x - offset, y - offset), "outer shape at " + offset);
      assertTrue(hasRectAt(mask, x - offset + 2, y - offset + 2), "cleared interior");
    }
    Element parallax = byId(svg, "abstract-feature-0");
    assertTrue(!hasRectAt(parallax, x - 6, y - 6), "Fresnel is not in Parallax mapping");
  }

  @Test
  void wovenViewDrawsEveryCoercionWithItsTypesCostAndConsumers() throws Exception {
    Woven glass = Woven.of(BUMPY_GLASS);
    Document svg = parse(glass.diagram().svg(TreeDiagram.View.WOVEN));
    List<Element> coercions = byClass(svg, "g", "coercion");
    List<WovenNode> inserted =
        glass.result().program().nodes().stream()
            .filter(n -> n.role() == WovenNode.Role.COERCION)
            .toList();
    assertEquals(7, inserted.size());
    assertEquals(inserted.size(), coercions.size());
    List<Element> links = byClass(svg, "polyline", "link");
    for (WovenNode c : inserted) {
      Element box = withAttribute(coercions, "data-key", "c:" + c.id());
      assertNotNull(box, c.label());
      assertEquals(
          List.of(
              c.atomName(),
              c.coercion().from() + " -> " + c.coercion().to(),
              "cost " + c.coercion().cost()),
          texts(box));
      assertEquals("0.75", box.getAttribute("opacity"), "dimmed");
      Set<String> fed = new LinkedHashSet<>();
      for (WovenNode n : glass.result().program().nodes()) {
        if (n.role() == WovenNode.Role.TERMINAL) continue;
        for (WovenNode.Input in : n.inputs()) {
          if (in.producer() == c.id())
            fed.add(n.role() == WovenNode.Role.ATOM ? "n:" + n.treeId() : "c:" + n.id());
        }
      }
      assertTrue(!fed.isEmpty(), c.label() + " feeds something");
      for (String to : fed) {
        assertTrue(
            links.stream()
                .anyMatch(
                    l ->
                        l.getAttribute("data-from").equals("c:" + c.id())
                            && l.getAttribute("data-to").equals(to)),
            c.label() + " -> " + to);
      }
    }
    // The terminal that writes the pixel colour, fed by the output node.
    WovenNode terminal =
        glass.result().program().nodes().stream()
            .filter(n -> n.role() == WovenNode.Role.TERMINAL)
            .findFirst()
            .orElseThrow();
    assertEquals(1, byClass(svg, "g", "terminal").size());
    assertTrue(
        links.stream()
            .anyMatch(
                l ->
                    l.getAttribute("data-from").equals("n:sum")
                        && l.getAttribute("data-to").equals("t:" + terminal.id())),
        "sum -> terminal");
    // Both panels: the woven one (left) and the abstract one (right), each with every tree node.
    assertEquals(2 * glass.tree().nodes().size(), byClass(svg, "g", "node").size());
  }

  @Test
  void aCoercionBetweenTwoNodesOfAFeatureIsInsideItsOutline() {
    Woven lambert = Woven.of(Path.of("../examples/lambert/lambert.tree"));
    DiagramGraph woven = DiagramGraph.ofProgram(lambert.tree(), lambert.result().program());
    DiagramGraph.Box normalize =
        woven.boxes().stream()
            .filter(
                b ->
                    b.lines().get(0).startsWith("Normalize")
                        && b.lines().get(0).endsWith("Direction"))
            .findFirst()
            .orElseThrow();
    assertEquals(List.of(0), normalize.features(), "light -> normalize -> diffuse, one feature");
    DiagramGraph.Box toWorld =
        woven.boxes().stream()
            .filter(b -> b.lines().get(0).equals("NormalObjectToWorld"))
            .findFirst()
            .orElseThrow();
    assertEquals(List.of(), toWorld.features(), "the normal comes from a varying, no feature");
  }

  @Test
  void sameInputSameBytes() {
    Woven glass = Woven.of(BUMPY_GLASS);
    String first = glass.diagram().html(TreeDiagram.View.WOVEN);
    for (int i = 0; i < 3; i++) {
      assertEquals(first, Woven.of(BUMPY_GLASS).diagram().html(TreeDiagram.View.WOVEN));
    }
  }

  @Test
  void theTableHasARowPerWovenNodeAndEveryLinkLandsOnARow() {
    Woven glass = Woven.of(BUMPY_GLASS);
    String html = glass.diagram().html(TreeDiagram.View.WOVEN);
    Set<String> rows = new LinkedHashSet<>(matches(html, "<tr id=\"(node-\\d+)\""));
    assertEquals(glass.result().program().nodes().size(), rows.size());
    List<String> targets = matches(html, "href=\"#(node-\\d+)\"");
    assertTrue(targets.size() >= 20, "links: " + targets.size());
    for (String t : targets) assertTrue(rows.contains(t), t);
    assertTrue(
        html.contains(
            "<code>vNormal_w</code> &lt;- <a href=\"#node-18\"><code>nUnit</code></a>"
                + " : VEC3_U_W_NOR <span class=\"why\">from coercion NormalizeNormal #18</span>"),
        html);
  }

  static Document parse(String xml) throws Exception {
    DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
    f.setNamespaceAware(false);
    return f.newDocumentBuilder()
        .parse(new ByteArrayInputStream(xml.getBytes(StandardCharsets.UTF_8)));
  }

  static List<Element> byClass(Document doc, String tag, String cls) {
    List<Element> found = new ArrayList<>();
    NodeList all = doc.getElementsByTagName(tag);
    for (int i = 0; i < all.getLength(); i++) {
      Element e = (Element) all.item(i);
      if (List.of(e.getAttribute("class").split(" ")).contains(cls)) found.add(e);
    }
    return found;
  }

  private static Element withAttribute(List<Element> elements, String name, String value) {
    for (Element e : elements) if (e.getAttribute(name).equals(value)) return e;
    return null;
  }

  private static Element byId(Document doc, String id) {
    NodeList all = doc.getElementsByTagName("mask");
    for (int i = 0; i < all.getLength(); i++) {
      Element e = (Element) all.item(i);
      if (e.getAttribute("id").equals(id)) return e;
    }
    throw new AssertionError("no mask " + id);
  }

  private static boolean hasRectAt(Element parent, int x, int y) {
    NodeList rects = parent.getElementsByTagName("rect");
    for (int i = 0; i < rects.getLength(); i++) {
      Element r = (Element) rects.item(i);
      if (r.getAttribute("x").equals(String.valueOf(x))
          && r.getAttribute("y").equals(String.valueOf(y))) {
        return true;
      }
    }
    return false;
  }

  private static List<String> texts(Element parent) {
    List<String> texts = new ArrayList<>();
    NodeList all = parent.getElementsByTagName("text");
    for (int i = 0; i < all.getLength(); i++) texts.add(all.item(i).getTextContent());
    return texts;
  }

  private static List<String> matches(String text, String regex) {
    List<String> found = new ArrayList<>();
    Matcher m = Pattern.compile(regex).matcher(text);
    while (m.find()) found.add(m.group(1));
    return found;
  }
}
