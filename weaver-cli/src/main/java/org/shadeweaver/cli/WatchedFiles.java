package org.shadeweaver.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.nio.file.attribute.FileTime;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import java.util.stream.Stream;

/**
 * The files a preview was built from (the tree and its imports, the atom folders' files, the scene
 * and the pictures it reads), each with its modification time and size when last looked at. Polled
 * rather than watched with inotify: a few dozen stat calls every 200 ms cost nothing, see every
 * kind of edit (in place, renamed over, deleted and recreated) on every file system, and keep the
 * preview single-threaded.
 */
final class WatchedFiles {
  /** A file as last seen: null fields when it did not exist. */
  private record Seen(FileTime modified, Long size) {}

  private final Map<Path, Seen> files = new LinkedHashMap<>();

  /** Watches these files, and these folders (atom folders) with everything under them. */
  WatchedFiles(Collection<Path> fileList, Collection<Path> folders) {
    for (Path f : fileList) files.put(f.toAbsolutePath().normalize(), seen(f));
    for (Path folder : folders) {
      try (Stream<Path> all = Files.walk(folder)) {
        // Folders too: their times change when a file is added or removed.
        all.forEach(f -> files.put(f.toAbsolutePath().normalize(), seen(f)));
      } catch (IOException | RuntimeException e) {
        files.put(folder.toAbsolutePath().normalize(), seen(folder)); // gone: watch for its return
      }
    }
  }

  /** Whether any file changed, appeared or went away since these were looked at. */
  boolean changed() {
    for (Map.Entry<Path, Seen> e : files.entrySet()) {
      if (!Objects.equals(e.getValue(), seen(e.getKey()))) return true;
    }
    return false;
  }

  int size() {
    return files.size();
  }

  private static Seen seen(Path f) {
    try {
      BasicFileAttributes a = Files.readAttributes(f, BasicFileAttributes.class);
      return new Seen(a.lastModifiedTime(), a.isDirectory() ? null : a.size());
    } catch (IOException | RuntimeException e) {
      return new Seen(null, null);
    }
  }
}
