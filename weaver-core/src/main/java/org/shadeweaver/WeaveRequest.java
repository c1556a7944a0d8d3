package org.shadeweaver;

import java.nio.file.Path;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.search.SearchOrder;
import org.shadeweaver.source.SourceFile;
import org.shadeweaver.tree.ImportPolicy;
import org.shadeweaver.tree.ShadeTree;

/**
 * What to weave: a tree (its file's text, or one built in code), the target profile, the
 * coercion order, whether to weave the vertex stage that feeds the fragment stage too, and the
 * atom variants to use (speed against accuracy: {@code unguarded}, {@code per-vertex}; see
 * {@link org.shadeweaver.atoms.AtomLibrary#VARIANT}), and whether unit varyings are renormalized
 * after interpolation (the default, accurate; false trusts them, cheaper), and where the tree's
 * imports may come from (by default relative to the importing file, anywhere; see {@link
 * ImportPolicy}).
 */
public record WeaveRequest(SourceFile treeSource, ShadeTree tree, Path treeFile, Profile profile,
    SearchOrder order, boolean vertexStage, java.util.List<String> variants,
    boolean renormalizeVaryings, ImportPolicy imports) {
  public WeaveRequest {
    if ((treeSource == null) == (tree == null) && treeFile == null) {
      throw new IllegalArgumentException("give a tree file, its text, or a tree");
    }
    profile = profile == null ? Profile.GLSL110 : profile;
    order = order == null ? SearchOrder.PAPER : order;
    variants = variants == null ? java.util.List.of() : java.util.List.copyOf(variants);
    imports = imports == null ? ImportPolicy.relative() : imports;
  }

  /** Weave the tree file at {@code path}. */
  public static WeaveRequest of(Path path) {
    return new WeaveRequest(null, null, path, null, null, false, null, true, null);
  }

  /** Weave tree-file text; {@code path} is only used in diagnostics. */
  public static WeaveRequest of(String path, String text) {
    return new WeaveRequest(new SourceFile(path, text), null, null, null, null, false, null, true, null);
  }

  /** Weave a tree built in code. */
  public static WeaveRequest of(ShadeTree tree) {
    return new WeaveRequest(null, tree, null, null, null, false, null, true, null);
  }

  public WeaveRequest withProfile(Profile p) {
    return new WeaveRequest(treeSource, tree, treeFile, p, order, vertexStage, variants, renormalizeVaryings, imports);
  }

  public WeaveRequest withOrder(SearchOrder o) {
    return new WeaveRequest(treeSource, tree, treeFile, profile, o, vertexStage, variants, renormalizeVaryings, imports);
  }

  /** Also weave the vertex stage (for rendering). */
  public WeaveRequest withVertexStage(boolean v) {
    return new WeaveRequest(treeSource, tree, treeFile, profile, order, v, variants, renormalizeVaryings, imports);
  }

  /** Renormalize interpolated unit varyings (true, the default) or trust them as unit. */
  public WeaveRequest withRenormalizedVaryings(boolean r) {
    return new WeaveRequest(treeSource, tree, treeFile, profile, order, vertexStage, variants, r, imports);
  }

  /** Resolve the tree's imports with this policy (roots to stay inside, folders to search). */
  public WeaveRequest withImports(ImportPolicy policy) {
    return new WeaveRequest(treeSource, tree, treeFile, profile, order, vertexStage, variants,
        renormalizeVaryings, policy);
  }

  /** Use these atom variants where they exist, the first listed first. */
  public WeaveRequest withVariants(java.util.List<String> v) {
    return new WeaveRequest(treeSource, tree, treeFile, profile, order, vertexStage, v, renormalizeVaryings, imports);
  }
}
