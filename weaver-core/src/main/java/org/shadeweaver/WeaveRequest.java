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
 * paper). Start from {@code of(...)} and change one thing at a time with the {@code with...}
 * methods.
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
    CostOrder costOrder) {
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
    return new WeaveRequest(null, null, path, null, null, false, null, true, null, null, null);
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
        new SourceFile(path, text), null, null, null, null, false, null, true, null, null, null);
  }

  /**
   * Weave a tree built in code.
   *
   * @param tree the tree
   * @return the request, every other choice the default
   */
  public static WeaveRequest of(ShadeTree tree) {
    return new WeaveRequest(null, tree, null, null, null, false, null, true, null, null, null);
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
        costOrder);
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
        costOrder);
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
        costOrder);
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
        costOrder);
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
        costOrder);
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
        costOrder);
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
        costOrder);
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
        c);
  }
}
