package org.shadeweaver.cli;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.Map;
import org.shadeweaver.source.DiagnosticCode;
import org.shadeweaver.source.Diagnostics;
import org.shadeweaver.source.Position;

/**
 * Writes a command's output files: all are checked first (a folder that exists and can be written,
 * no folder in the way), then each is written to a temporary file beside it and moved into place,
 * so a failure leaves neither a half-written file nor an old one destroyed. A symbolic link is
 * written through (the file it names is replaced, the link kept), and what is not a file at all
 * ({@code -o /dev/null}, {@code /dev/stdout}, a named pipe) is written to directly: moving a file
 * onto it would replace the device with a file.
 */
final class FileOutputs {
  private FileOutputs() {}

  /** Writes every file; false after reporting the problems (nothing written when checks fail). */
  static boolean write(Map<Path, String> texts, Report report) {
    Diagnostics d = new Diagnostics();
    for (Path p : texts.keySet()) check(p, d);
    if (!d.hasErrors()) {
      for (Map.Entry<Path, String> e : texts.entrySet()) {
        if (!writeOne(e.getKey(), e.getValue(), d)) break;
      }
    }
    report.add(d.list());
    return !d.hasErrors();
  }

  private static void check(Path target, Diagnostics d) {
    Position at = new Position(target.toString(), 0, 0);
    Path parent = target.toAbsolutePath().getParent();
    if (isDevice(target)) {
      // A device or pipe, written to directly: only it must be writable.
      if (!Files.isWritable(target)) {
        d.error(DiagnosticCode.USAGE_CANNOT_WRITE, at, "cannot write: permission denied");
      }
    } else if (Files.isDirectory(target)) {
      d.error(DiagnosticCode.USAGE_CANNOT_WRITE, at, "cannot write: it is a folder");
    } else if (parent == null || !Files.isDirectory(parent)) {
      d.error(
          DiagnosticCode.USAGE_CANNOT_WRITE,
          at,
          "cannot write: no folder " + (target.getParent() == null ? "." : target.getParent()));
    } else if (!Files.isWritable(parent) || (Files.exists(target) && !Files.isWritable(target))) {
      d.error(DiagnosticCode.USAGE_CANNOT_WRITE, at, "cannot write: permission denied");
    }
  }

  private static boolean writeOne(Path target, String text, Diagnostics d) {
    Path temp = null;
    try {
      if (isDevice(target)) {
        Files.writeString(target, text, StandardCharsets.UTF_8);
        return true;
      }
      Path file = Files.isSymbolicLink(target) ? target.toRealPath() : target;
      Path parent = file.toAbsolutePath().getParent();
      temp = Files.createTempFile(parent, "." + file.getFileName(), ".tmp");
      Files.writeString(temp, text, StandardCharsets.UTF_8);
      try {
        Files.move(temp, file, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
      } catch (AtomicMoveNotSupportedException e) {
        Files.move(temp, file, StandardCopyOption.REPLACE_EXISTING);
      }
      return true;
    } catch (IOException e) {
      d.error(
          DiagnosticCode.USAGE_CANNOT_WRITE,
          new Position(target.toString(), 0, 0),
          "cannot write: "
              + (e instanceof AccessDeniedException
                  ? "permission denied"
                  : e instanceof NoSuchFileException
                      ? "no such folder"
                      : String.valueOf(e.getMessage())));
      return false;
    } finally {
      if (temp != null) {
        try {
          Files.deleteIfExists(temp);
        } catch (IOException ignored) {
          // A leftover temporary file next to the output is harmless.
        }
      }
    }
  }

  /** True when the path names something that exists and is neither a file nor a folder. */
  static boolean isDevice(Path p) {
    return Files.exists(p) && !Files.isRegularFile(p) && !Files.isDirectory(p);
  }

  /**
   * True when two paths name one file: equal once absolute and normal, or the same file on disk.
   */
  static boolean same(Path a, Path b) {
    try {
      if (a.toAbsolutePath().normalize().equals(b.toAbsolutePath().normalize())) return true;
      return Files.exists(a) && Files.exists(b) && Files.isSameFile(a, b);
    } catch (IOException | InvalidPathException e) {
      return false;
    }
  }
}
