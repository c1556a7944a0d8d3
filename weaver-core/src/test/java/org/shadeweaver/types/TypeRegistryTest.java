package org.shadeweaver.types;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.shadeweaver.Fixtures;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.source.SourceFile;

class TypeRegistryTest {
  private final TypeRegistry types = Fixtures.standard().types();

  private SemanticType t(String name) {
    return types.parse(name);
  }

  @Test
  void theThreeSpellingsOfThePaperParse() {
    assertEquals("VEC3_U_W_NOR_F", t("VEC3_U_W_NOR_F").toString());
    assertEquals("VEC3_T", t("VEC3__T__").toString());
    assertEquals("VEC3_W_VEC", t("VEC3_W_VEC_").toString());
  }

  @Test
  void codesMayComeInAnyOrderAndPrintCanonically() {
    assertEquals(t("VEC3_U_W_NOR_F"), t("VEC3_F_NOR_W_U"));
    assertEquals("VEC3_U_W_NOR_F", t("VEC3_NOR_F_U_W").toString());
    assertEquals("VEC4_RGB", t("VEC4__RGB").toString());
  }

  @Test
  void wildcardDimensionIsVecUnderscore() {
    SemanticType any = t("VEC_");
    assertEquals("VEC_", any.toString());
    assertEquals("VEC_W_VEC", t("VEC_W_VEC").toString());
    assertNull(any.storage());
    assertTrue(t("VEC3_W_VEC").isCoveredBy(t("VEC_W")));
    assertTrue(t("VEC2_TEX").isCoveredBy(any));
    assertFalse(t("FLOAT").isCoveredBy(any));
  }

  @Test
  void aUnitVectorSatisfiesAnAnyLengthInput() {
    assertTrue(t("VEC3_U_W_VEC").isCoveredBy(t("VEC3_W_VEC")));
    assertFalse(t("VEC3_W_VEC").isCoveredBy(t("VEC3_U_W_VEC")));
    assertFalse(t("VEC3_O_VEC").isCoveredBy(t("VEC3_W_VEC")));
    assertFalse(t("VEC4_W_VEC").isCoveredBy(t("VEC3_W_VEC")));
    assertTrue(t("VEC3_W_NOR").isCoveredBy(t("VEC3")));
    assertFalse(t("VEC3").isCoveredBy(t("VEC3_W_NOR")));
  }

  @Test
  void storageTypesFollowDimensionAndPrecision() {
    assertEquals("vec3", t("VEC3_U_W_NOR_F").storage());
    assertEquals("vec3", t("VEC3_W").storage());
    assertEquals("ivec3", t("VEC3_I").storage());
    assertEquals("bvec2", t("VEC2_B").storage());
    assertEquals("float", t("FLOAT").storage());
    assertEquals("int", t("INT").storage());
    assertEquals("bool", t("BOOL").storage());
    assertEquals("mat4", t("MAT4_O2W_NOR").storage());
    assertEquals("mat3", t("MAT3_T2O_UNI").storage());
    assertEquals("sampler2D", t("TEX2D").storage());
    assertEquals("samplerCube", t("TEXCUBE").storage());
    assertTrue(t("TEX2D").isOpaque());
  }

  @Test
  void matrixCodesArePairsOfBases() {
    assertEquals("MAT4_O2W_NOR", t("MAT4_NOR_O2W").toString());
    assertEquals("O2W", t("MAT4_O2W").code("transform"));
    assertTrue(t("MAT4_O2W_NOR").isCoveredBy(t("MAT4_O2W")));
  }

  @Test
  void thePapersCubeMapNamesAreAliasesWithAWarning() {
    Diagnostics d = new Diagnostics();
    SemanticType a = types.parse("TEX3D", new Position("a.atom", 2, 20), d);
    SemanticType b = types.parse("TEX4D", new Position("a.atom", 3, 20), d);
    assertEquals(t("TEXCUBE"), a);
    assertEquals(t("TEXCUBE"), b);
    assertFalse(d.hasErrors());
    assertEquals(2, d.list().size());
    assertEquals(DiagnosticCode.TYPE_ALIAS, d.list().get(0).code());
    assertTrue(d.list().get(0).message().contains("TEXCUBE"));
  }

  @Test
  void unknownCodesAreErrorsPositionedAtTheCode() {
    Diagnostics d = new Diagnostics();
    assertNull(types.parse("VEC3_W_QQ", new Position("a.atom", 4, 10), d));
    assertEquals(DiagnosticCode.TYPE_UNKNOWN_CODE, d.list().get(0).code());
    assertEquals(17, d.list().get(0).position().column());
    assertTrue(d.list().get(0).message().contains("'QQ'"), d.list().get(0).message());
  }

  @Test
  void unknownKindsAndRepeatedAxesAreErrors() {
    Diagnostics d = new Diagnostics();
    assertNull(types.parse("VEC9_W", new Position("a", 1, 1), d));
    assertNull(types.parse("VEC3_W_O", new Position("a", 1, 1), d));
    assertNull(types.parse("FLOAT_W", new Position("a", 1, 1), d));
    assertEquals(
        List.of(
            DiagnosticCode.TYPE_UNKNOWN_KIND,
            DiagnosticCode.TYPE_AXIS_TWICE,
            DiagnosticCode.TYPE_UNKNOWN_CODE),
        d.list().stream().map(x -> x.code()).toList());
  }

  @Test
  void variablesStandForABasisAndBindOnDemand() {
    SemanticType v = t("VEC3_U_$s_NOR");
    assertTrue(v.hasVariables());
    assertEquals("VEC3_U_$s_NOR", v.toString());
    assertEquals(Map.of("$s", "W"), v.bindingsToBeCoveredBy(t("VEC3_U_W_NOR")));
    assertNull(v.bindingsToBeCoveredBy(t("VEC3_U_W_VEC")));
    assertEquals(t("VEC3_U_W_NOR"), v.bind(Map.of("$s", "W")));
    assertEquals(t("VEC3_U_NOR"), v.withoutVariables());
  }

  @Test
  void aRegistryInAnAtomFolderAddsAnAxisWithoutCode() {
    SourceFile extra = new SourceFile("types.registry", "axis colorspace LIN SRGB : vector\n");
    AtomLibrary.Loaded loaded = AtomLibrary.fromSources(List.of(extra), List.of(), true);
    assertFalse(loaded.hasErrors(), loaded.diagnostics().toString());
    TypeRegistry extended = loaded.library().types();
    SemanticType srgb = extended.parse("VEC3_SRGB_RGB");
    assertEquals("VEC3_RGB_SRGB", srgb.toString());
    assertFalse(srgb.isCoveredBy(extended.parse("VEC3_RGB_LIN")));
    assertTrue(srgb.isCoveredBy(extended.parse("VEC3_RGB")));
  }

  @Test
  void malformedRegistryLinesArePositioned() {
    Diagnostics d = new Diagnostics();
    new TypeRegistry()
        .read(
            new SourceFile("bad.registry", "axis a B : vector\nwhat is this\n" + "axis b C\n"), d);
    assertEquals(2, d.list().size());
    assertEquals(2, d.list().get(0).position().line());
    assertEquals(3, d.list().get(1).position().line());
  }
}
