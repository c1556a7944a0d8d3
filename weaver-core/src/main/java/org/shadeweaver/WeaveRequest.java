package org.shadeweaver;

import java.nio.file.Path;
import java.util.List;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.search.SearchOrder;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.space.CostOrder;
import org.shadeweaver.space.SpaceModel;
import org.shadeweaver.tree.ImportPolicy;
import org.shadeweaver.tree.ShadeTree;

/**
 * What to weave: a tree (its file's text, or one built in code), the target profile, the coercion
 * order, whether to weave the vertex stage that feeds the fragment stage too, and the atom variants
 * to use (speed against accuracy: {@code unguarded}, {@code per-vertex}; see {@link
 * org.shadeweaver.atoms.AtomLibrary#VARIANT}), whether unit varyings are renormalized after
 * interpolation (the default, accurate; false trusts them, cheaper), where the tree's imports may
 * come from (by default relative to the importing file, anywhere; see {@link ImportPolicy}), what
 * the application declares about its spaces, and how space inference ranks costs (space-free
 * paper), whether ambiguity warnings are errors ({@code strict}), and which node is the output
 * ({@code output}: null for the tree's own, another node id for a node preview). Start from {@code
 * of(...)} and change one thing at a time with the {@code with...} methods.
 *
 * @param treeSource the tree file's text, or null
 * @param tree a tree built in code, or null
 * @param treeFile the tree file to read, or null
 * @param profile the target dialect (default GLSL 1.10)
 * @param order how coercion paths are ranked (default the paper's)
 * @param vertexStage whether the vertex stage is woven too
 * @param variants the atom variants to use, the first listed first
 * @param renormalizeVaryings whether interpolated unit varyings are renormalized per pixel
 * @param imports where the tree's imports may come from
 * @param spaces the unitary transforms the application declares
 * @param costOrder how space inference ranks candidate programs
 * @param strict whether ambiguity warnings are errors
 * @param output the node to weave as the output, or null for the tree's own
 */
public record WeaveRequest(
    SourceFile treeSource,
    ShadeTree tree,
    Path treeFile,
    Profile profile,
    SearchOrder order,
    boolean vertexStage,
    List<String> variants,
    boolean renormalizeVaryings,
    ImportPolicy imports,
    SpaceModel spaces,
    CostOrder costOrder,
    boolean strict,
    String output) {
  /**
   * Checks that a tree is given and fills in the defaults for what is not.
   *
   * @param treeSource the tree file's text, or null
   * @param tree a tree built in code, or null
   * @param treeFile the tree file to read, or null
   * @param profile the target dialect (default GLSL 1.10)
   * @param order how coercion paths are ranked (default the paper's)
   * @param vertexStage whether the vertex stage is woven too
   * @param variants the atom variants to use, the first listed first
   * @param renormalizeVaryings whether interpolated unit varyings are renormalized per pixel
   * @param imports where the tree's imports may come from
   * @param spaces the unitary transforms the application declares
   * @param costOrder how space inference ranks candidate programs
   * @param strict whether ambiguity warnings are errors
   * @param output the node to weave as the output, or null for the tree's own
   */
  public WeaveRequest {
    if ((treeSource == null) == (tree == null) && treeFile == null) {
      throw new IllegalArgumentException("give a tree file, its text, or a tree");
    }
    profile = profile == null ? Profile.GLSL110 : profile;
    order = order == null ? SearchOrder.PAPER : order;
    variants = variants == null ? List.of() : List.copyOf(variants);
    imports = imports == null ? ImportPolicy.relative() : imports;
    spaces = spaces == null ? SpaceModel.safe() : spaces;
    costOrder = costOrder == null ? CostOrder.LEXICOGRAPHIC : costOrder;
  }

  /**
   * Weave the tree file at {@code path}.
   *
   * @param path the tree file
   * @return the request, every other choice the default
   */
  public static WeaveRequest of(Path path) {
    return new WeaveRequest(
        null, null, path, null, null, false, null, true, null, null, null, false, null);
  }

  /**
   * Weave tree-file text; {@code path} is only used in diagnostics.
   *
   * @param path the path diagnostics print
   * @param text the tree file's text
   * @return the request, every other choice the default
   */
  public static WeaveRequest of(String path, String text) {
    return new WeaveRequest(
        new SourceFile(path, text),
        null,
        null,
        null,
        null,
        false,
        null,
        true,
        null,
        null,
        null,
        false,
        null);
  }

  /**
   * Weave a tree built in code.
   *
   * @param tree the tree
   * @return the request, every other choice the default
   */
  public static WeaveRequest of(ShadeTree tree) {
    return new WeaveRequest(
        null, tree, null, null, null, false, null, true, null, null, null, false, null);
  }

  /**
   * {@return this request for another target}
   *
   * @param p the target dialect
   */
  public WeaveRequest withProfile(Profile p) {
    return new WeaveRequest(
        treeSource,
        tree,
        treeFile,
        p,
        order,
        vertexStage,
        variants,
        renormalizeVaryings,
        imports,
        spaces,
        costOrder,
        strict,
        output);
  }

  /**
   * {@return this request with another coercion order}
   *
   * @param o how coercion paths are ranked
   */
  public WeaveRequest withOrder(SearchOrder o) {
    return new WeaveRequest(
        treeSource,
        tree,
        treeFile,
        profile,
        o,
        vertexStage,
        variants,
        renormalizeVaryings,
        imports,
        spaces,
        costOrder,
        strict,
        output);
  }

  /**
   * Also weave the vertex stage (for rendering).
   *
   * @param v whether to weave the vertex stage
   * @return the changed request
   */
  public WeaveRequest withVertexStage(boolean v) {
    return new WeaveRequest(
        treeSource,
        tree,
        treeFile,
        profile,
        order,
        v,
        variants,
        renormalizeVaryings,
        imports,
        spaces,
        costOrder,
        strict,
        output);
  }

  /**
   * Renormalize interpolated unit varyings (true, the default) or trust them as unit.
   *
   * @param r whether to renormalize
   * @return the changed request
   */
  public WeaveRequest withRenormalizedVaryings(boolean r) {
    return new WeaveRequest(
        treeSource,
        tree,
        treeFile,
        profile,
        order,
        vertexStage,
        variants,
        r,
        imports,
        spaces,
        costOrder,
        strict,
        output);
  }

  /**
   * Resolve the tree's imports with this policy (roots to stay inside, folders to search).
   *
   * @param policy the import policy
   * @return the changed request
   */
  public WeaveRequest withImports(ImportPolicy policy) {
    return new WeaveRequest(
        treeSource,
        tree,
        treeFile,
        profile,
        order,
        vertexStage,
        variants,
        renormalizeVaryings,
        policy,
        spaces,
        costOrder,
        strict,
        output);
  }

  /**
   * Use these atom variants where they exist, the first listed first.
   *
   * @param v variant names, such as {@code unguarded}
   * @return the changed request
   */
  public WeaveRequest withVariants(List<String> v) {
    return new WeaveRequest(
        treeSource,
        tree,
        treeFile,
        profile,
        order,
        vertexStage,
        v,
        renormalizeVaryings,
        imports,
        spaces,
        costOrder,
        strict,
        output);
  }

  /**
   * What the application declares about its spaces (which transforms are unitary); the default
   * declares nothing unitary, the safe choice.
   *
   * @param s the unitary transforms declared
   * @return the changed request
   */
  public WeaveRequest withSpaces(SpaceModel s) {
    return new WeaveRequest(
        treeSource,
        tree,
        treeFile,
        profile,
        order,
        vertexStage,
        variants,
        renormalizeVaryings,
        imports,
        s,
        costOrder,
        strict,
        output);
  }

  /**
   * How space inference ranks candidate programs (default: pixel, then vertex, then model).
   *
   * @param c the cost order
   * @return the changed request
   */
  public WeaveRequest withCostOrder(CostOrder c) {
    return new WeaveRequest(
        treeSource,
        tree,
        treeFile,
        profile,
        order,
        vertexStage,
        variants,
        renormalizeVaryings,
        imports,
        spaces,
        c,
        strict,
        output);
  }

  /**
   * Make the ambiguity warnings (links the tree leaves implicit, {@link
   * org.shadeweaver.source.DiagnosticCode#isAmbiguity}) errors, for CI ({@code --strict}).
   *
   * @param s whether ambiguity warnings are errors
   * @return a copy with that setting
   */
  public WeaveRequest withStrict(boolean s) {
    return new WeaveRequest(
        treeSource,
        tree,
        treeFile,
        profile,
        order,
        vertexStage,
        variants,
        renormalizeVaryings,
        imports,
        spaces,
        costOrder,
        s,
        output);
  }

  /**
   * Weave with the node {@code id} as the output instead of the tree's own (a node preview: a value
   * that is no colour reaches the pixel through a preview atom chosen by its semantic type, see
   * {@code weaver render --node}); null for the tree's own.
   *
   * @param id the tree node to show, or null
   * @return a copy with that output
   */
  public WeaveRequest withOutput(String id) {
    return new WeaveRequest(
        treeSource,
        tree,
        treeFile,
        profile,
        order,
        vertexStage,
        variants,
        renormalizeVaryings,
        imports,
        spaces,
        costOrder,
        strict,
        id);
  }
}
