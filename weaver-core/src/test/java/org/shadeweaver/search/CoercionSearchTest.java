package org.shadeweaver.search;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.shadeweaver.Fixtures;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.types.TypeRegistry;

public class CoercionSearchTest {
  /** A direct but dear coercion T to W, and a cheaper two-step detour through O. */
  public static final String DETOUR =
      """
      !!! START DirectT2W
      !!! @coercion cost=10
      !!! @param a:VEC3_T_VEC
      !!! @return b:VEC3_W_VEC
      b = a;
      !!! END DirectT2W
      !!! START StepT2O
      !!! @coercion cost=1
      !!! @param a:VEC3_T_VEC
      !!! @return b:VEC3_O_VEC
      b = a;
      !!! END StepT2O
      !!! START StepO2W
      !!! @coercion cost=1
      !!! @param a:VEC3_O_VEC
      !!! @return b:VEC3_W_VEC
      b = a;
      !!! END StepO2W
      """;

  private static AtomLibrary detour() {
    AtomLibrary.Loaded loaded = Fixtures.withAtoms(false, DETOUR);
    assertFalse(loaded.hasErrors(), loaded.diagnostics().toString());
    return loaded.library();
  }

  private static List<String> names(CoercionPath p) {
    return p.steps().stream().map(s -> s.coercion().name()).toList();
  }

  @Test
  void shortestBeatsCheaperButLongerInThePapersOrder() {
    AtomLibrary lib = detour();
    CoercionSearch paper =
        new CoercionSearch(lib.coercions(), SearchOrder.PAPER, CostModel.declared());
    CoercionPath p =
        paper.find(lib.types().parse("VEC3_T_VEC"), lib.types().parse("VEC3_W_VEC")).orElseThrow();
    assertEquals(List.of("DirectT2W"), names(p));
    assertEquals(10, p.cost());
  }

  @Test
  void cheaperButLongerWinsInTheCheapestOrder() {
    AtomLibrary lib = detour();
    CoercionSearch cheapest =
        new CoercionSearch(lib.coercions(), SearchOrder.CHEAPEST, CostModel.declared());
    CoercionPath p =
        cheapest
            .find(lib.types().parse("VEC3_T_VEC"), lib.types().parse("VEC3_W_VEC"))
            .orElseThrow();
    assertEquals(List.of("StepT2O", "StepO2W"), names(p));
    assertEquals(2, p.cost());
    assertEquals("VEC3_W_VEC", p.result().toString());
  }

  @Test
  void aCostModelReplacesDeclaredCosts() {
    AtomLibrary lib = detour();
    CostModel dearSteps = a -> a.name().startsWith("Step") ? 100 : a.cost();
    CoercionSearch cheapest = new CoercionSearch(lib.coercions(), SearchOrder.CHEAPEST, dearSteps);
    assertEquals(
        List.of("DirectT2W"),
        names(
            cheapest
                .find(lib.types().parse("VEC3_T_VEC"), lib.types().parse("VEC3_W_VEC"))
                .orElseThrow()));
  }

  @Test
  void pathsLongerThanSevenStepsAreNotConsidered() {
    StringBuilder registry = new StringBuilder("axis hop");
    for (int i = 0; i <= 8; i++) registry.append(" H").append(i);
    registry.append(" : vector\n");
    StringBuilder atoms = new StringBuilder();
    for (int i = 0; i < 8; i++) {
      atoms
          .append("!!! START Hop")
          .append(i)
          .append("\n!!! @coercion cost=1\n!!! @param a:VEC3_H")
          .append(i)
          .append("\n!!! @return b:VEC3_H")
          .append(i + 1)
          .append("\nb = a;\n!!! END Hop")
          .append(i)
          .append('\n');
    }
    AtomLibrary.Loaded loaded =
        AtomLibrary.fromSources(
            List.of(new SourceFile("types.registry", registry.toString())),
            List.of(new SourceFile("hops.atom", atoms.toString())),
            false);
    assertFalse(loaded.hasErrors(), loaded.diagnostics().toString());
    TypeRegistry t = loaded.library().types();
    CoercionSearch search =
        new CoercionSearch(loaded.library().coercions(), SearchOrder.PAPER, CostModel.declared());
    assertEquals(7, search.find(t.parse("VEC3_H0"), t.parse("VEC3_H7")).orElseThrow().length());
    assertTrue(search.find(t.parse("VEC3_H0"), t.parse("VEC3_H8")).isEmpty(), "8 steps is too far");
    CoercionSearch deeper =
        new CoercionSearch(
            loaded.library().coercions(), SearchOrder.PAPER, CostModel.declared(), 8);
    assertEquals(8, deeper.find(t.parse("VEC3_H0"), t.parse("VEC3_H8")).orElseThrow().length());
  }

  @Test
  void theStandardLibraryTakesATangentNormalToAUnitWorldNormalInFiveSteps() {
    AtomLibrary lib = Fixtures.standard();
    CoercionSearch search =
        new CoercionSearch(lib.coercions(), SearchOrder.PAPER, CostModel.declared());
    CoercionPath p =
        search
            .find(lib.types().parse("VEC3_T_NOR"), lib.types().parse("VEC3_U_W_NOR"))
            .orElseThrow();
    assertEquals(
        List.of(
            "NormalTangentToObject",
            "ExtendNormal",
            "NormalObjectToWorld",
            "TruncateNormal",
            "NormalizeNormal"),
        names(p));
    List<String> chain = new ArrayList<>();
    for (CoercionPath.Step s : p.steps()) chain.add(s.result().toString());
    assertEquals(
        List.of("VEC3_O_NOR", "VEC4_O_NOR", "VEC4_W_NOR", "VEC3_W_NOR", "VEC3_U_W_NOR"), chain);
  }

  @Test
  void aNormalNeverBecomesADirection() {
    AtomLibrary lib = Fixtures.standard();
    CoercionSearch search =
        new CoercionSearch(lib.coercions(), SearchOrder.PAPER, CostModel.declared());
    assertTrue(
        search.find(lib.types().parse("VEC3_T_NOR"), lib.types().parse("VEC3_W_VEC")).isEmpty());
    assertTrue(search.find(lib.types().parse("VEC4_RGB"), lib.types().parse("FLOAT")).isEmpty());
  }

  @Test
  void carriedAxesAndResets() {
    AtomLibrary lib = Fixtures.standard();
    TypeRegistry t = lib.types();
    Atom extend = lib.atom("ExtendDirection");
    assertEquals(
        "VEC4_U_W_VEC_F", CoercionSearch.apply(extend, t.parse("VEC3_U_W_VEC_F")).toString());
    Atom toWorld = lib.atom("DirectionObjectToWorld");
    assertEquals(
        "VEC4_W_VEC",
        CoercionSearch.apply(toWorld, t.parse("VEC4_U_O_VEC")).toString(),
        "a non-unitary transform loses unit length");
    assertEquals(null, CoercionSearch.apply(toWorld, t.parse("VEC4_U_W_VEC")));
  }
}
