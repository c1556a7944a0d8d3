package org.shadeweaver.source;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The text of one input file, with its lines, so diagnostics can quote the offending line. Lines
 * end at a line feed, a carriage return followed by a line feed, or a carriage return alone, as in
 * editors and in glslang: a carriage return can never hide inside a line.
 */
public final class SourceFile {
  private final String path;
  private final String text;
  private final List<String> lines;

  /**
   * Text given in memory, as a tree or atom file built by a tool rather than read from disk.
   *
   * @param path the path diagnostics print for this text
   * @param text the whole text
   */
  public SourceFile(String path, String text) {
    this.path = path;
    this.text = text;
    this.lines = splitLines(text);
  }

  /**
   * Reads a file as UTF-8. Returns null and reports a diagnostic when it cannot be read, is larger
   * than {@link Limits#MAX_FILE_BYTES} (found before more than that is read, so a huge or endless
   * file costs nothing) or is not text (a NUL byte or malformed UTF-8), so garbage never reaches a
   * parser.
   *
   * @param file the file to read
   * @param diagnostics where a file that cannot be read is reported
   * @return the file's text, or null when it was reported
   */
  public static SourceFile read(Path file, Diagnostics diagnostics) {
    String shown = file.toString();
    byte[] bytes;
    try {
      bytes = readAtMost(file, Limits.MAX_FILE_BYTES + 1);
    } catch (IOException e) {
      diagnostics.error(
          DiagnosticCode.FILE_UNREADABLE,
          new Position(shown, 1, 1),
          "cannot read file: " + describe(e));
      return null;
    }
    return fromBytes(shown, bytes, diagnostics);
  }

  // At most `limit` bytes. A regular file under the limit is read into one array of its size (the
  // common case, several times faster than the stream's growing buffers); anything else (a pipe, a
  // file too large, one whose size changed under us) is read again by the bounded stream.
  private static byte[] readAtMost(Path file, int limit) throws IOException {
    if (Files.isRegularFile(file)) {
      long size = Files.size(file);
      if (size < limit) {
        try (InputStream in = Files.newInputStream(file)) {
          byte[] bytes = new byte[(int) size];
          if (in.readNBytes(bytes, 0, bytes.length) == bytes.length && in.read() < 0) return bytes;
        }
      }
    }
    try (InputStream in = Files.newInputStream(file)) {
      return in.readNBytes(limit);
    }
  }

  /**
   * Decodes bytes as UTF-8 text, reporting binary content, and more than {@link
   * Limits#MAX_FILE_BYTES} bytes, as an error.
   *
   * @param path the path diagnostics print for these bytes
   * @param bytes the file's content
   * @param diagnostics where oversized or binary content is reported
   * @return the decoded text, or null when it was reported
   */
  public static SourceFile fromBytes(String path, byte[] bytes, Diagnostics diagnostics) {
    if (bytes.length > Limits.MAX_FILE_BYTES) {
      diagnostics.error(
          DiagnosticCode.LIMIT_FILE_SIZE,
          new Position(path, 1, 1),
          "file is larger"
              + " than the limit of "
              + Limits.MAX_FILE_BYTES
              + " bytes (16 MiB); nothing of it is read");
      return null;
    }
    for (int i = 0; i < bytes.length; i++) {
      if (bytes[i] == 0) {
        diagnostics.error(
            DiagnosticCode.FILE_NOT_TEXT,
            new Position(path, 1, 1),
            "not a text file (NUL byte at offset " + i + ")");
        return null;
      }
    }
    try {
      String text =
          StandardCharsets.UTF_8
              .newDecoder()
              .onMalformedInput(CodingErrorAction.REPORT)
              .onUnmappableCharacter(CodingErrorAction.REPORT)
              .decode(ByteBuffer.wrap(bytes))
              .toString();
      if (text.startsWith("\uFEFF")) text = text.substring(1);
      return new SourceFile(path, text);
    } catch (CharacterCodingException e) {
      diagnostics.error(
          DiagnosticCode.FILE_NOT_TEXT, new Position(path, 1, 1), "not a UTF-8 text file");
      return null;
    }
  }

  private static String describe(IOException e) {
    if (e instanceof java.nio.file.NoSuchFileException) return "no such file";
    if (e instanceof java.nio.file.AccessDeniedException) return "permission denied";
    String message = e.getMessage();
    return message == null ? e.getClass().getSimpleName() : message;
  }

  private static List<String> splitLines(String text) {
    List<String> result = new ArrayList<>();
    int start = 0;
    for (int i = 0; i < text.length(); i++) {
      char c = text.charAt(i);
      if (c == '\n' || c == '\r') {
        result.add(text.substring(start, i));
        if (c == '\r' && i + 1 < text.length() && text.charAt(i + 1) == '\n') i++;
        start = i + 1;
      }
    }
    if (start < text.length()) result.add(text.substring(start));
    return List.copyOf(result);
  }

  /**
   * Reports, and returns false for, text longer than {@link Limits#MAX_FILE_BYTES} characters or
   * with a line longer than {@link Limits#MAX_LINE_LENGTH}: a parser calls this first and reads
   * nothing of such a file. (Text read with {@link #read} was bounded already; text given in memory
   * is bounded here.)
   *
   * @param diagnostics where an oversized text or line is reported
   * @return true when the text may be parsed
   */
  public boolean withinLimits(Diagnostics diagnostics) {
    if (text.length() > Limits.MAX_FILE_BYTES) {
      diagnostics.error(
          DiagnosticCode.LIMIT_FILE_SIZE,
          at(1, 1),
          "text is longer than the limit"
              + " of "
              + Limits.MAX_FILE_BYTES
              + " characters; nothing of it is read");
      return false;
    }
    return Limits.checkLines(this, diagnostics);
  }

  /** {@return the path diagnostics print for this file} */
  public String path() {
    return path;
  }

  /** {@return the whole text, a byte order mark dropped} */
  public String text() {
    return text;
  }

  /** {@return the lines, without their line ends} */
  public List<String> lines() {
    return lines;
  }

  /**
   * The 1-based line, or "" when out of range.
   *
   * @param number the 1-based line number
   * @return the line's text
   */
  public String line(int number) {
    return number >= 1 && number <= lines.size() ? lines.get(number - 1) : "";
  }

  /**
   * {@return a position in this file, for a diagnostic}
   *
   * @param line the 1-based line
   * @param column the 1-based column
   */
  public Position at(int line, int column) {
    return new Position(path, line, column);
  }
}
