package org.shadeweaver.tree;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/** The import policies of {@link ImportPolicy}: folders to look in, and roots to stay inside. */
final class SearchPath implements ImportPolicy {
  private final List<Path> includes;
  private final List<Path> roots;

  SearchPath(List<Path> includes, List<Path> roots) {
    this.includes = List.copyOf(includes);
    List<Path> absolute = new ArrayList<>();
    for (Path r : roots) absolute.add(r.toAbsolutePath().normalize());
    this.roots = List.copyOf(absolute);
  }

  @Override
  public Resolution resolve(Path importingFile, String name) {
    Path relative;
    try {
      relative = Path.of(name);
    } catch (InvalidPathException e) {
      return Resolution.missing("not a file name");
    }
    Path base = importingFile.getParent();
    List<Path> candidates = new ArrayList<>();
    candidates.add(base == null ? relative : base.resolve(relative));
    if (!relative.isAbsolute()) for (Path dir : includes) candidates.add(dir.resolve(relative));
    List<String> looked = new ArrayList<>();
    for (Path c : candidates) {
      if (!roots.isEmpty() && !lexicallyInside(c)) {
        looked.add(c + " is outside the import roots");
        continue;
      }
      looked.add(c.toString());
      if (!Files.isRegularFile(c)) continue;
      if (!roots.isEmpty() && !reallyInside(c)) {
        return Resolution.denied(
            "it leads outside the import roots (" + String.join(", ", rootNames()) + ")");
      }
      return Resolution.found(c);
    }
    if (!roots.isEmpty() && candidates.stream().noneMatch(this::lexicallyInside)) {
      return Resolution.denied(
          "it is outside the import roots (" + String.join(", ", rootNames()) + ")");
    }
    return Resolution.missing(
        looked.size() == 1
            ? "no such file (" + looked.get(0) + ")"
            : "no such file (looked for " + String.join("; ", looked) + ")");
  }

  private boolean lexicallyInside(Path p) {
    Path n = p.toAbsolutePath().normalize();
    for (Path r : roots) if (n.startsWith(r)) return true;
    return false;
  }

  private boolean reallyInside(Path p) {
    try {
      Path real = p.toRealPath();
      for (Path r : roots) {
        if (Files.exists(r) && real.startsWith(r.toRealPath())) return true;
      }
    } catch (IOException e) {
      return false;
    }
    return false;
  }

  private List<String> rootNames() {
    List<String> out = new ArrayList<>();
    for (Path r : roots) out.add(r.toString());
    return out;
  }
}
