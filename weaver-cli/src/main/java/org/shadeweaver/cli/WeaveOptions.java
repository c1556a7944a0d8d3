package org.shadeweaver.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.search.SearchOrder;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;
import org.shadeweaver.space.CostOrder;
import org.shadeweaver.space.SpaceModel;
import org.shadeweaver.tree.ImportPolicy;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.Option;
import picocli.CommandLine.TypeConversionException;

/**
 * The options of every command that weaves (weave, check, explain, render, golden, preview,
 * diagram), declared once: the coercion order, atom variants, renormalization, what the application
 * declares about its spaces for space-free trees, and whether ambiguity warnings are errors. {@link
 * #apply} puts them on a request.
 */
final class WeaveOptions {
  @Option(
      names = "--coercion-order",
      paramLabel = "ORDER",
      converter = OrderConverter.class,
      description =
          "paper (fewest steps, then lowest cost; default) or cheapest (lowest cost, then fewest"
              + " steps).")
  SearchOrder order = SearchOrder.PAPER;

  @Option(
      names = "--variant",
      paramLabel = "NAME",
      description =
          "Use the NAME variant of atoms where one exists (Atom@NAME), trading accuracy for"
              + " speed: unguarded (numerics without guards), per-vertex (view and light vectors per"
              + " vertex); repeatable, the first listed wins.")
  List<String> variants = new ArrayList<>();

  @Option(
      names = "--skip-renormalization",
      description =
          "Trust unit varyings as unit after interpolation instead of renormalizing them"
              + " per pixel (cheaper; interpolation shortens them between vertices).")
  boolean skipRenormalization;

  @Option(
      names = "--unitary",
      paramLabel = "LIST",
      split = ",",
      converter = TransformConverter.class,
      description =
          "Transforms the application guarantees unitary (rigid: no scale or shear), such"
              + " as O2W,W2E,T2O; each with its inverse. Default: none, the safe choice (metric work"
              + " in eye space).")
  List<String> unitary = new ArrayList<>();

  @Option(
      names = "--cost-order",
      paramLabel = "ORDER",
      converter = CostOrderConverter.class,
      description =
          "How space inference ranks programs: lexicographic (pixel, vertex, model;"
              + " default) or wireframe (vertex first).")
  CostOrder costOrder = CostOrder.LEXICOGRAPHIC;

  @Option(
      names = "--strict",
      description =
          "Make the ambiguity warnings errors (W008-W012: a link decided only by arrow order, an"
              + " unused parent, one output feeding two params, one default uniform read by"
              + " several nodes of an atom, an overridden pin), for CI.")
  boolean strict;

  @Option(
      names = "--include",
      paramLabel = "DIR",
      description =
          "Also look for imported trees in DIR, after the importing file's folder; repeatable.")
  List<Path> includes = new ArrayList<>();

  /** The request with these options; the unitary transforms only when given (see below). */
  WeaveRequest apply(WeaveRequest request) {
    WeaveRequest r =
        request
            .withOrder(order)
            .withVariants(variants)
            .withRenormalizedVaryings(!skipRenormalization)
            .withCostOrder(costOrder)
            .withStrict(strict)
            .withImports(ImportPolicy.searching(includes));
    return unitary.isEmpty() ? r : r.withSpaces(new SpaceModel(new LinkedHashSet<>(unitary)));
  }

  /** The declared unitary transforms, or null when none were given (a scene's then hold). */
  Set<String> unitaryOrNull() {
    return unitary.isEmpty() ? null : new LinkedHashSet<>(unitary);
  }

  /** Every --variant names a variant some loaded atom has ({@code Atom@NAME}). */
  boolean knownVariants(AtomLibrary library, Report report) {
    Set<String> known = variantNames(library);
    Diagnostics d = new Diagnostics();
    for (String v : variants) {
      if (!known.contains(v)) {
        d.error(
            DiagnosticCode.USAGE_UNKNOWN_VARIANT,
            Position.synthetic("command line"),
            "--variant '"
                + v
                + "' is no variant of the loaded atoms ("
                + (known.isEmpty() ? "they have none" : "they have " + String.join(", ", known))
                + ")");
      }
    }
    report.add(d.list());
    return !d.hasErrors();
  }

  /**
   * The variants the library's atoms have ({@code Atom@NAME}), sorted; the vertex stage's aside.
   */
  static Set<String> variantNames(AtomLibrary library) {
    Set<String> known = new TreeSet<>();
    for (Atom a : library.atoms()) {
      int at = a.name().lastIndexOf(AtomLibrary.VARIANT);
      if (at >= 0) known.add(a.name().substring(at + AtomLibrary.VARIANT.length()));
    }
    known.removeAll(AtomLibrary.WEAVER_VARIANTS);
    return known;
  }

  static final class OrderConverter implements ITypeConverter<SearchOrder> {
    @Override
    public SearchOrder convert(String value) {
      SearchOrder o = SearchOrder.named(value);
      if (o == null) {
        throw new TypeConversionException(
            "unknown coercion order '" + value + "' (paper, cheapest)");
      }
      return o;
    }
  }

  static final class TransformConverter implements ITypeConverter<String> {
    @Override
    public String convert(String value) {
      if (!SpaceModel.isTransform(value)) {
        throw new TypeConversionException(
            "unknown transform '"
                + value
                + "' (X2Y with X and Y"
                + " among T, O, W, E: O2W, W2E, T2O, ...)");
      }
      return value;
    }
  }

  static final class CostOrderConverter implements ITypeConverter<CostOrder> {
    @Override
    public CostOrder convert(String value) {
      CostOrder o = CostOrder.named(value);
      if (o == null) {
        throw new TypeConversionException(
            "unknown cost order '" + value + "' (lexicographic, wireframe)");
      }
      return o;
    }
  }
}
