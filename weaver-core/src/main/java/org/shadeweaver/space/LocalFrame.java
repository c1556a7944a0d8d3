package org.shadeweaver.space;

import java.util.List;
import java.util.Map;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.Port;
import org.shadeweaver.types.SemanticType;

/**
 * The space-free paper's second optimization of section 2.4: the vectors a local frame is built
 * from have constant coordinates in it, so they are neither interpolated nor transformed, and a dot
 * product with one is a component access ({@code dot(n, l)} with {@code n = (0, 0, 1)} is {@code
 * l.z}, which glslang and the driver fold). The tangent frame of the standard library's coercions
 * is built from the mesh attributes {@code aTangent} and {@code aNormal} ({@code
 * NormalObjectToTangent@vertex-stage}); its normal is the third basis vector. So a space-free
 * varying whose vertex atom passes {@code aNormal} through unchanged ({@code FreeVaryingNormal}'s
 * {@code meshNormal}) is, in tangent space, the constant unit vector (0, 0, 1), exactly when the
 * frame is orthonormal: when the application declares {@code T2O} unitary. Without that declaration
 * nothing changes.
 */
public final class LocalFrame {
  /** The mesh attribute the tangent frame takes its normal (third basis vector) from. */
  public static final String FRAME_NORMAL = "aNormal";

  /** The frame normal in tangent space, as GLSL. */
  public static final String FRAME_NORMAL_IN_TANGENT_SPACE = "vec3(0.0, 0.0, 1.0)";

  private final AtomLibrary library;
  private final SpaceModel spaces;
  private final List<String> variants;

  /**
   * The local frame of one weave.
   *
   * @param library the atoms, for the vertex atoms of space-free varyings
   * @param spaces the declared unitary transforms
   * @param variants the variant names the weave asks for
   */
  public LocalFrame(AtomLibrary library, SpaceModel spaces, List<String> variants) {
    this.library = library;
    this.spaces = spaces;
    this.variants = List.copyOf(variants);
  }

  /**
   * True when {@code varying} (a space-free varying as a fragment atom declares it) is a basis
   * vector of the tangent frame and {@code space} is that frame with its orthonormality declared.
   *
   * @param varying the declared varying, its type with a basis variable
   * @param space the basis code it would be taken to
   * @return whether it is a constant there
   */
  public boolean isConstant(Global varying, String space) {
    if (!"T".equals(space) || !spaces.isUnitary("T", "O") || !varying.type().hasVariables()) {
      return false;
    }
    if (!"NOR".equals(varying.type().code("interpretation"))) return false;
    Atom base = library.vertexProvider(varying.name());
    Atom provider = base == null ? null : library.resolve(base.name(), variants);
    if (provider == null || provider.params().size() != 1 || provider.returns().size() != 1) {
      return false;
    }
    Port in = provider.params().get(0);
    Port out = provider.returns().get(0);
    String body = provider.body().replaceAll("\\s+", "");
    return FRAME_NORMAL.equals(in.defaultGlobal())
        && body.equals(out.name() + "=" + in.name() + ";");
  }

  /**
   * The type of the constant: the varying in tangent space, unit (and so no longer only bounded).
   *
   * @param varying the declared varying
   * @return its type as the constant (0, 0, 1)
   */
  public static SemanticType constantType(Global varying) {
    SemanticType t = varying.type().withoutVariables();
    for (String slot : varying.type().slots()) {
      if (slot != null && slot.startsWith("$")) {
        t = varying.type().bind(Map.of(slot, "T"));
        break;
      }
    }
    return t.with("length", "U").with("bounded", null);
  }
}
