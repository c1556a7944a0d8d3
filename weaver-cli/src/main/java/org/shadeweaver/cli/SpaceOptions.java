package org.shadeweaver.cli;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.space.CostOrder;
import org.shadeweaver.space.SpaceModel;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.Option;
import picocli.CommandLine.TypeConversionException;

/** What the application declares about its spaces, for space-free trees: every weaving command. */
final class SpaceOptions {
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

  WeaveRequest apply(WeaveRequest request) {
    Set<String> declared = new LinkedHashSet<>(unitary);
    return request.withSpaces(new SpaceModel(declared)).withCostOrder(costOrder);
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
