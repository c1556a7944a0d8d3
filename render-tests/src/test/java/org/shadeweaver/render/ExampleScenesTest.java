package org.shadeweaver.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import org.shadeweaver.WeaveRequest;
import org.shadeweaver.WeaveResult;
import org.shadeweaver.Weaver;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.Diagnostics;

/**
 * Every example folder (one with a tree or a reference shader) has a {@code scene.scene} that
 * parses, and gives the woven Vulkan fragment shader of the folder's tree every uniform and sampler
 * it reads: no defaults, and nothing unused except the light and projector that only a vertex stage
 * reads.
 */
class ExampleScenesTest {
  @TempDir Path work;

  @TestFactory
  Stream<DynamicTest> everyExampleHasAMatchingScene() throws IOException {
    Path examples = Path.of("examples");
    List<Path> folders;
    try (Stream<Path> list = Files.list(examples)) {
      folders =
          list.filter(
                  p ->
                      Files.exists(p.resolve(p.getFileName() + ".tree"))
                          || Files.exists(p.resolve("reference.frag")))
              .sorted()
              .toList();
    }
    assertFalse(folders.isEmpty());
    return folders.stream()
        .map(
            folder ->
                DynamicTest.dynamicTest(
                    folder.getFileName().toString(),
                    () -> {
                      Path sceneFile = folder.resolve("scene.scene");
                      assertTrue(Files.exists(sceneFile), "missing " + sceneFile);
                      Diagnostics d = new Diagnostics();
                      Scene scene = new SceneParser(d).read(sceneFile);
                      assertNotNull(scene, () -> messages(d));
                      Path tree = folder.resolve(folder.getFileName() + ".tree");
                      if (!Files.exists(tree)) return;
                      WeaveResult woven =
                          new Weaver(AtomLibrary.standard().library())
                              .weave(WeaveRequest.of(tree).withProfile(Profile.VULKAN));
                      assertTrue(woven.succeeded(), () -> woven.errors().toString());
                      RenderInputs in =
                          RenderInputs.prepare(
                              scene,
                              null,
                              woven.shaderInterface(),
                              work.resolve(folder.getFileName().toString()),
                              d);
                      assertNotNull(in, () -> messages(d));
                      List<Diagnostic> unexpected =
                          d.list().stream()
                              .filter(
                                  x ->
                                      !x.message().contains("reads the light")
                                          && !x.message().contains("reads the projector"))
                              .toList();
                      assertEquals(List.of(), unexpected, () -> messages(d));
                    }));
  }

  private static String messages(Diagnostics d) {
    return String.join("\n", d.list().stream().map(Diagnostic::format).toList());
  }
}
