package org.shadeweaver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.LongRange;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.program.WovenNode;
import org.shadeweaver.search.SearchOrder;
import org.shadeweaver.validate.GlslangValidator;

/** Properties of weaving random well-formed trees over the standard library. */
class WeaverProperties {
  private static final Weaver WEAVER = new Weaver(Fixtures.standard());
  private static final Set<String> RESERVED = Profile.GLSL110.reservedWords();

  private static WeaveResult weave(long seed, int size, Profile profile, SearchOrder order) {
    String tree = RandomTrees.generate(Fixtures.standard(), seed, size, 6);
    return WEAVER.weave(WeaveRequest.of("random.tree", tree).withProfile(profile).withOrder(order));
  }

  @Property(tries = 300)
  void weavingNeverFailsAndIsDeterministic(
      @ForAll @LongRange(min = 0, max = 1_000_000) long seed,
      @ForAll @IntRange(min = 1, max = 40) int size) {
    WeaveResult first = weave(seed, size, Profile.GLSL330, SearchOrder.PAPER);
    assertTrue(first.succeeded(), () -> Fixtures.messages(first.diagnostics()));
    WeaveResult second = weave(seed, size, Profile.GLSL330, SearchOrder.PAPER);
    assertEquals(first.glsl(), second.glsl());
  }

  @Property(tries = 200)
  void theSortRespectsEveryEdgeAndNamesAreUniqueAndNeverReserved(
      @ForAll @LongRange(min = 0, max = 1_000_000) long seed,
      @ForAll @IntRange(min = 1, max = 40) int size) {
    WeaveResult r = weave(seed, size, Profile.GLSL110, SearchOrder.PAPER);
    List<WovenNode> nodes = r.program().nodes();
    Set<String> locals = new HashSet<>();
    java.util.Map<Integer, Integer> position = new java.util.HashMap<>();
    for (int i = 0; i < nodes.size(); i++) position.put(nodes.get(i).id(), i);
    for (int i = 0; i < nodes.size(); i++) {
      WovenNode n = nodes.get(i);
      if (n.role() == WovenNode.Role.TERMINAL) continue;
      for (WovenNode.Input in : n.inputs()) {
        if (in.producer() != 0)
          assertTrue(position.get(in.producer()) < i, "a value is made before it is read");
        if (in.opaque()) continue;
        String name = in.local();
        assertTrue(locals.add(name), "unique: " + name);
        assertTrue(
            !RESERVED.contains(name) && !name.startsWith("gl_") && !name.contains("__"), name);
      }
      for (WovenNode.Output out : n.outputs()) {
        String name = out.local();
        assertTrue(locals.add(name), "unique: " + name);
        assertTrue(!RESERVED.contains(name), name);
      }
    }
  }

  @Property(tries = 200)
  void insertedCoercionsChainTheirTypes(
      @ForAll @LongRange(min = 0, max = 1_000_000) long seed,
      @ForAll @IntRange(min = 1, max = 40) int size,
      @ForAll SearchOrder order) {
    WeaveResult r = weave(seed, size, Profile.GLSL110, order);
    for (WovenNode n : r.program().nodes()) {
      for (WovenNode.Input in : n.inputs()) {
        assertTrue(
            in.valueType().withoutVariables().isCoveredBy(in.type().withoutVariables())
                || in.type().hasVariables(),
            () -> in + " into " + n.label());
      }
      if (n.role() == WovenNode.Role.COERCION) {
        assertEquals(n.coercion().to(), n.outputs().get(0).type());
        assertEquals(n.coercion().from(), n.inputs().get(0).valueType());
      }
    }
  }

  /** At least 200 glslang validations per build, spread over the three profiles. */
  @Property(tries = 210)
  void glslangAcceptsWhatIsWoven(
      @ForAll @LongRange(min = 0, max = 1_000_000) long seed,
      @ForAll @IntRange(min = 1, max = 25) int size,
      @ForAll("profiles") Profile profile) {
    WeaveResult r = weave(seed, size, profile, SearchOrder.PAPER);
    GlslangValidator.Result check = new GlslangValidator().validate(r.glsl(), profile);
    assertEquals(
        GlslangValidator.Status.ACCEPTED, check.status(), () -> check.output() + "\n" + r.glsl());
  }

  @net.jqwik.api.Provide
  net.jqwik.api.Arbitrary<Profile> profiles() {
    return net.jqwik.api.Arbitraries.of(Profile.all());
  }

  @Example
  void aHundredNodeTreeWeavesAndValidates() {
    WeaveResult r = weave(42, 100, Profile.VULKAN, SearchOrder.PAPER);
    assertTrue(r.succeeded());
    assertTrue(new GlslangValidator().validate(r.glsl(), Profile.VULKAN).accepted());
  }
}
