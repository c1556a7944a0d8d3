package org.shadeweaver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.emit.ShaderVariable;
import org.shadeweaver.program.LinkSource;
import org.shadeweaver.program.WovenNode;
import org.shadeweaver.search.CoercionSearchTest;
import org.shadeweaver.search.SearchOrder;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.tree.ShadeTree;

class WeaverTest {
  static final String BUMPY_GLASS =
      """
      shader "Bumpy glass"
      node parallax = ParallaxHeight
      node normals  = NormalMap
      node refl     = Reflect
      node envRefl  = CubeMap
      node fresnel  = Fresnel
      node modRefl  = Modulate
      node refr     = Refract
      node envRefr  = CubeMap
      node invert   = "1-x"
      node modRefr  = Modulate
      node sum      = "+"
      parallax -> normals -> refl -> envRefl -> modRefl -> sum
      normals -> refr -> envRefr -> modRefr -> sum
      normals -> fresnel -> modRefl
      fresnel -> invert -> modRefr
      feature "Parallax mapping" { parallax normals }
      feature "Reflection" { refl envRefl fresnel modRefl }
      feature "Refraction" { refr envRefr fresnel invert modRefr }
      """;

  private static int count(String text, String regex) {
    Matcher m = Pattern.compile(regex).matcher(text);
    int n = 0;
    while (m.find()) n++;
    return n;
  }

  private static WovenNode node(WeaveResult r, String id) {
    WovenNode n = r.program().node(id);
    if (n == null) throw new AssertionError("no node " + id);
    return n;
  }

  private static WovenNode byId(WeaveResult r, int id) {
    for (WovenNode n : r.program().nodes()) if (n.id() == id) return n;
    throw new AssertionError("no node #" + id);
  }

  private static WovenNode.Input link(WeaveResult r, String id, String param) {
    WovenNode.Input in = node(r, id).input(param);
    if (in == null) throw new AssertionError("no link " + id + "." + param);
    return in;
  }

  /** The return or global a linked value was coerced from (itself when it was not). */
  private static String root(WeaveResult r, WovenNode.Input in) {
    while (in.producer() != 0 && byId(r, in.producer()).role() == WovenNode.Role.COERCION) {
      in = byId(r, in.producer()).inputs().get(0);
    }
    return in.value();
  }

  /** The identifier of a node's first return. */
  private static String output(WeaveResult r, String id) {
    return node(r, id).outputs().get(0).local();
  }

  @Test
  void bumpyGlassHasTheAppendixStructure() {
    WeaveResult r = Fixtures.woven(Fixtures.standard(), BUMPY_GLASS);
    String glsl = r.glsl();
    assertEquals(
        1, count(glsl, "// coercion NormalTangentToObject"), "the normal goes to world space once");
    assertEquals(1, count(glsl, "// coercion NormalizeNormal"));
    String normal = link(r, "refl", "vNormal_w").value();
    assertEquals(normal, link(r, "fresnel", "vNormal_w").value());
    assertEquals(normal, link(r, "refr", "vNormal_w").value());
    assertEquals(2, count(glsl, "textureCube\\(evtCubeMap, "), "both CubeMaps read one map");
    assertEquals(1, count(glsl, "uniform TEXCUBE evtCubeMap;"));
    assertEquals(output(r, "modRefl"), link(r, "sum", "a").value());
    assertEquals(output(r, "modRefr"), link(r, "sum", "b").value());
    assertEquals(output(r, "fresnel"), link(r, "invert", "x").value());
    assertEquals(output(r, "invert"), link(r, "modRefr", "factor").value());
    assertTrue(glsl.contains("gl_FragColor = sum;"));
    assertTrue(
        glsl.contains("// coercion NormalObjectToWorld: VEC4_O_NOR -> VEC4_W_NOR (cost 4)"), glsl);
    assertTrue(glsl.contains("// Fresnel, node 'fresnel' [Reflection, Refraction]"));
    assertEquals(List.of(), r.diagnostics());
  }

  @Test
  void nodeIdsFollowTopologicalPositionAndConflictsAreRenamedInBothNodes() {
    WeaveResult r = Fixtures.woven(Fixtures.standard(), BUMPY_GLASS);
    assertEquals(4, node(r, "envRefl").id());
    assertEquals(8, node(r, "envRefr").id());
    assertTrue(r.glsl().contains("colorFromEvt_4 = textureCube(evtCubeMap, cubetexCoo_4);"));
    assertTrue(r.glsl().contains("colorFromEvt_8 = textureCube(evtCubeMap, cubetexCoo_8);"));
    assertTrue(r.glsl().contains("    x = fresnelRatio;"), "a name used once stays");
  }

  @Test
  void weavingIsDeterministic() {
    String a = Fixtures.woven(Fixtures.standard(), BUMPY_GLASS).glsl();
    String b =
        new Weaver(AtomLibrary.standard().library())
            .weave(WeaveRequest.of("test.tree", BUMPY_GLASS))
            .glsl();
    assertEquals(a, b);
  }

  @Test
  void defaultGlobalsAreLinkedAndCoercedWhenNeeded() {
    WeaveResult r =
        Fixtures.weave(
            Fixtures.standard(),
            """
        node n = NormalMap
        node r = Reflect
        node c = CubeMap
        r -> c
        n -> c
        """
                .replace("n -> c\n", "output c\nn -> r\n"));
    assertTrue(r.succeeded(), Fixtures.messages(r.diagnostics()));
    WovenNode.Input incoming = link(r, "r", "vIncoming");
    assertEquals(LinkSource.DEFAULT_GLOBAL, incoming.source());
    assertEquals("vIncoming_w", root(r, incoming));
    assertEquals(
        "NormalizeNonzeroDirection",
        byId(r, incoming.producer()).atomName(),
        "the default is coerced, by plain normalize: the view vector is nonzero and bounded");
    WovenNode.Input coords = link(r, "n", "bumpCoords");
    assertEquals(LinkSource.DEFAULT_GLOBAL, coords.source());
    assertEquals("texCoo", coords.value());
    assertTrue(
        r.glsl().contains("textureCube(evtCubeMap, cubetexCoo)"), "samplers are substituted");
  }

  @Test
  void anUnlinkedInputGetsANewUniformNamedAfterIt() {
    WeaveResult r =
        Fixtures.weave(Fixtures.standard(), "node c = CubeMap\nnode m = Modulate\nc -> m\n");
    assertTrue(r.succeeded(), Fixtures.messages(r.diagnostics()));
    WovenNode.Input factor = link(r, "m", "factor");
    assertEquals(LinkSource.NEW_UNIFORM, factor.source());
    assertEquals("factor", factor.value());
    assertTrue(r.glsl().contains("uniform FLOAT factor;"));
    assertTrue(r.glsl().contains("factor_2 = factor;"), r.glsl());
    WovenNode.Input coords = link(r, "c", "cubetexCoo");
    assertEquals("cubetexCoo", coords.value());
    Diagnostic warning = r.diagnostics().get(0);
    assertEquals(DiagnosticCode.WEAVE_NEW_UNIFORM, warning.code());
    assertFalse(warning.isError());
    ShaderVariable u = r.shaderInterface().variable("factor");
    assertTrue(u.introduced());
    assertEquals(List.of("node 'm' (Modulate)"), u.requestedBy());
  }

  @Test
  void theTwoInputsOfPlusTakeDifferentParents() {
    WeaveResult r =
        Fixtures.woven(
            Fixtures.standard(),
            """
        node e1 = CubeMap
        node e2 = CubeMap
        node s = "+"
        e1 -> s
        e2 -> s
        """);
    assertEquals(output(r, "e1"), link(r, "s", "a").value());
    assertEquals(output(r, "e2"), link(r, "s", "b").value());
  }

  @Test
  void theSameParentServesBothInputsWhenItIsTheOnlyOne() {
    WeaveResult r =
        Fixtures.woven(Fixtures.standard(), "node e = CubeMap\nnode s = \"+\"\ne -> s\n");
    assertEquals(link(r, "s", "a").value(), link(r, "s", "b").value());
  }

  @Test
  void pinnedPortsOverrideTheHeuristics() {
    String tree =
        """
        node f = Fresnel
        node g = Fresnel
        node i = "1-x"
        node e = CubeMap
        node m = Modulate
        f -> i
        g.fresnelRatio -> i.x
        e -> m
        i -> m
        """;
    WeaveResult r = Fixtures.woven(Fixtures.standard(), tree);
    assertEquals(output(r, "g"), link(r, "i", "x").value());
  }

  @Test
  void anImpossiblePinIsAPositionedError() {
    WeaveResult r =
        Fixtures.weave(
            Fixtures.standard(),
            "node e = CubeMap\nnode i = \"1-x\"\nnode m = Modulate\ne.colorFromEvt -> i.x\ne -> m\ni -> m\n");
    assertFalse(r.succeeded());
    assertNull(r.glsl());
    assertEquals(1, r.errors().size(), Fixtures.messages(r.diagnostics()));
    Diagnostic d = r.errors().get(0);
    assertEquals(DiagnosticCode.WEAVE_PIN_UNSATISFIED, d.code());
    assertEquals(4, d.position().line());
    assertEquals(19, d.position().column());
  }

  @Test
  void aCoercionProductIsReusedByLaterConsumers() {
    WeaveResult r =
        Fixtures.woven(
            Fixtures.standard(),
            """
        node n = NormalMap
        node a = Reflect
        node b = Refract
        node ea = CubeMap
        node eb = CubeMap
        node s = "+"
        n -> a -> ea -> s
        n -> b -> eb -> s
        """);
    assertEquals(1, count(r.glsl(), "// coercion NormalizeNormal"));
    assertEquals(1, count(r.glsl(), "// coercion Normalize\\w*Direction"));
    assertEquals(link(r, "a", "vNormal_w").value(), link(r, "b", "vNormal_w").value());
  }

  @Test
  void theCheapestOrderIsAnOption() {
    AtomLibrary lib =
        Fixtures.library(
            CoercionSearchTest.DETOUR
                    .replace("VEC3_W_VEC", "VEC3_E_VEC")
                    .replace("VEC3_T_VEC", "VEC3_T_NOR")
                    .replace("VEC3_O_VEC", "VEC3_S_NOR")
                    .replace("b:VEC3_E_VEC", "b:VEC3_E_NOR")
                + """
        !!! START UseEye
        !!! @param n:VEC3_E_NOR
        !!! @return c:VEC4_RGB
        c = vec4(n, 1.0);
        !!! END UseEye
        """);
    String tree = "node m = NormalMap\nnode u = UseEye\nm -> u\n";
    String paper = Fixtures.weave(lib, tree, Profile.GLSL110, SearchOrder.PAPER).glsl();
    String cheapest = Fixtures.weave(lib, tree, Profile.GLSL110, SearchOrder.CHEAPEST).glsl();
    assertTrue(paper.contains("// coercion DirectT2W"), paper);
    assertFalse(paper.contains("StepT2O"));
    assertTrue(
        cheapest.contains("// coercion StepT2O") && cheapest.contains("// coercion StepO2W"),
        cheapest);
  }

  @Test
  void renamingTrapsStayCorrect() {
    AtomLibrary lib =
        Fixtures.library(
            """
        !!! START Swizzle
        !!! @param x:FLOAT
        !!! @param v:VEC3
        !!! @return xOffset:FLOAT
        float xOffset2 = v.x;
        xOffset = x + v.x + xOffset2;
        !!! END Swizzle
        !!! START Mixer
        !!! @param mix:FLOAT
        !!! @param xOffset:FLOAT
        !!! @return c:VEC4_RGB
        c = vec4(mix * xOffset);
        !!! END Mixer
        """);
    WeaveResult r =
        Fixtures.woven(lib, "node a = Swizzle\nnode b = Swizzle\nnode m = Mixer\na -> m\nb -> m\n");
    String glsl = r.glsl();
    assertTrue(glsl.contains("xOffset_1 = x_1 + v_1.x + xOffset2;"), glsl);
    assertTrue(glsl.contains("xOffset_2 = x_2 + v_2.x + xOffset2;"), glsl);
    assertTrue(glsl.contains("c = vec4(mix_3 * xOffset_3);"), glsl);
    assertFalse(Pattern.compile("\\bmix\\b\\s*;").matcher(glsl).find(), "no variable named mix");
  }

  @Test
  void typeVariablesBindToWhatTheyAreLinkedTo() {
    AtomLibrary lib =
        Fixtures.library(
            """
        !!! START Shade
        !!! @param n:VEC3_U_$s_NOR
        !!! @param l:VEC3_U_$s_VEC = lightDir
        !!! @uniform lightDir:VEC3_U_T_VEC
        !!! @return c:VEC4_RGB
        c = vec4(max(dot(n, l), 0.0));
        !!! END Shade
        """);
    String tree = "node n = NormalMap\nnode s = Shade\nn -> s\n";
    // A metric atom (the default class for one with a basis variable) runs in eye space when
    // nothing is declared unitary, whatever its inputs cost to bring there.
    WovenNode safe = node(Fixtures.woven(lib, tree), "s");
    assertEquals("VEC3_U_E_NOR", safe.input("n").type().toString());
    // With every transform unitary, tangent space is cheapest: both inputs are there already.
    WeaveResult r =
        new Weaver(lib)
            .weave(
                WeaveRequest.of("t.tree", tree)
                    .withSpaces(
                        new org.shadeweaver.space.SpaceModel(
                            java.util.Set.of("T2O", "O2W", "W2E"))));
    assertTrue(r.succeeded(), () -> Fixtures.messages(r.diagnostics()));
    WovenNode s = node(r, "s");
    assertEquals("VEC3_U_T_NOR", s.input("n").type().toString());
    assertEquals("VEC3_U_T_VEC", s.input("l").type().toString());
    assertEquals("VEC3_U_T_VEC", link(r, "s", "l").valueType().toString());
    assertEquals("T", r.spaces().spaces().get("s"));
  }

  @Test
  void theOutputMustGiveAColor() {
    // A normal map's normal is shown through a preview atom; a projective coordinate has none.
    assertTrue(Fixtures.weave(Fixtures.standard(), "node n = NormalMap\n").succeeded());
    WeaveResult r = Fixtures.weave(Fixtures.standard(), "node n = LightSpaceCoord\n");
    assertEquals(DiagnosticCode.WEAVE_NO_COLOR, r.errors().get(0).code());
  }

  @Test
  void nodesThatDoNotReachTheOutputAreLeftOutWithAWarning() {
    WeaveResult r =
        Fixtures.weave(Fixtures.standard(), "node e = CubeMap\nnode f = Fresnel\noutput e\n");
    assertTrue(r.succeeded());
    assertEquals(DiagnosticCode.TREE_UNREACHABLE, r.diagnostics().get(0).code());
    assertFalse(r.glsl().contains("Fresnel"));
  }

  @Test
  void cyclesAreRejectedWithTheCycle() {
    WeaveResult r =
        Fixtures.weave(
            Fixtures.standard(),
            "node a = Modulate\nnode b = Modulate\nnode c = \"+\"\na -> b\nb -> a\nb -> c\n");
    Diagnostic d = r.errors().get(0);
    assertEquals(DiagnosticCode.TREE_CYCLE, d.code());
    assertTrue(d.message().contains("'a' -> 'b' -> 'a'"), d.message());
    assertEquals(4, d.position().line());
  }

  @Test
  void aTreeBuiltInCodeWeavesLikeAFile() {
    ShadeTree tree =
        ShadeTree.builder("code")
            .node("e", "CubeMap")
            .node("m", "Modulate")
            .node("f", "Fresnel")
            .arrow("e", "m")
            .arrow("f", "m")
            .build();
    WeaveResult r =
        new Weaver(Fixtures.standard()).weave(WeaveRequest.of(tree).withProfile(Profile.VULKAN));
    assertTrue(r.succeeded(), Fixtures.messages(r.diagnostics()));
    assertNotNull(r.shaderInterface().variable("evtCubeMap"));
    assertEquals(2, r.shaderInterface().variable("evtCubeMap").binding());
    assertTrue(r.glsl().startsWith("#version 450\n"));
  }

  @Test
  void onlyUsedMacrosGlobalsAndRoutinesAreEmitted() {
    WeaveResult r = Fixtures.woven(Fixtures.standard(), "node e = CubeMap\n");
    String glsl = r.glsl();
    assertFalse(glsl.contains("refractOrReflect"));
    assertFalse(glsl.contains("matNorO2W"));
    assertFalse(glsl.contains("#define VEC3_T_NOR"));
    assertTrue(glsl.contains("#define VEC4_RGB vec4"));
    assertFalse(glsl.contains("environmentMap"));
  }
}
