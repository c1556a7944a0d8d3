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
 * so a failure leaves neither a half-written file nor an old one destroyed.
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
    if (Files.isDirectory(target)) {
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
      Path parent = target.toAbsolutePath().getParent();
      temp = Files.createTempFile(parent, "." + target.getFileName(), ".tmp");
      Files.writeString(temp, text, StandardCharsets.UTF_8);
      try {
        Files.move(
            temp, target, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
      } catch (AtomicMoveNotSupportedException e) {
        Files.move(temp, target, StandardCopyOption.REPLACE_EXISTING);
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
