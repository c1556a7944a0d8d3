package org.shadeweaver;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/**
 * Random space-free trees, as tree-file text, for the space-inference benchmark: groups of
 * space-free lighting nodes (a light vector and Lambert, and half of the time a view vector and
 * Blinn-Phong), some sharing another group's light vector, their colours summed by a chain of
 * AddRgb nodes. About {@code freeNodes} space-free nodes; deterministic for a seed.
 */
public final class SpaceFreeTrees {
  private SpaceFreeTrees() {}

  public static String generate(long seed, int freeNodes) {
    Random random = new Random(seed);
    StringBuilder nodes = new StringBuilder("shader \"space-free " + seed + "\"\n");
    StringBuilder arrows = new StringBuilder();
    List<String> colors = new ArrayList<>();
    List<String> lights = new ArrayList<>();
    int free = 0;
    for (int g = 0; free < freeNodes; g++) {
      String light;
      if (!lights.isEmpty() && random.nextInt(4) == 0) {
        light = lights.get(lights.size() - 1 - random.nextInt(Math.min(4, lights.size())));
      } else {
        light = "l" + g;
        nodes.append("node ").append(light).append(" = FreeLightVector\n");
        lights.add(light);
        free++;
      }
      String diffuse = "d" + g;
      nodes.append("node ").append(diffuse).append(" = FreeLambert\n");
      arrows.append(light).append(" -> ").append(diffuse).append('\n');
      free++;
      String color = diffuse;
      if (random.nextBoolean()) {
        String view = "v" + g;
        String specular = "s" + g;
        String sum = "a" + g;
        nodes.append("node ").append(view).append(" = FreeViewVector\n");
        nodes.append("node ").append(specular).append(" = FreeBlinnSpecular\n");
        nodes.append("node ").append(sum).append(" = AddRgb\n");
        arrows.append(light).append(" -> ").append(specular).append(".toLight\n");
        arrows.append(view).append(" -> ").append(specular).append(".toEye\n");
        arrows.append(diffuse).append(" -> ").append(sum).append('\n');
        arrows.append(specular).append(" -> ").append(sum).append('\n');
        free += 2;
        color = sum;
      }
      colors.add(color);
    }
    String total = colors.get(0);
    for (int i = 1; i < colors.size(); i++) {
      String sum = "t" + i;
      nodes.append("node ").append(sum).append(" = AddRgb\n");
      arrows.append(total).append(" -> ").append(sum).append('\n');
      arrows.append(colors.get(i)).append(" -> ").append(sum).append('\n');
      total = sum;
    }
    return nodes.append(arrows).append("output ").append(total).append('\n').toString();
  }
}
