package org.shadeweaver.render;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.shadeweaver.Weaver;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.Diagnostics;

/**
 * Golden-image checks for a folder of trees, for a user's CI as for ours: every {@code NAME.tree}
 * whose folder holds a {@code scene.scene} and a {@code golden/NAME.png} is rendered and compared
 * ({@link GoldenImages}); every render must also be free of NaN and Inf. Writes an HTML report
 * (expected, actual, amplified difference) and a JUnit XML report. With {@code update}, rewrites
 * the goldens (and makes missing ones) and lists what changed. The driver that made the goldens is
 * recorded in {@code golden-driver.txt} at the folder's top and printed on a mismatch.
 */
public final class GoldenRun {
  /**
   * One tree to check.
   *
   * @param name the tree's name, its path under the folder
   * @param tree the tree file
   * @param scene the scene file beside it
   * @param golden the golden image
   */
  public record Case(String name, Path tree, Path scene, Path golden) {}

  /**
   * What one case gave.
   *
   * @param c the case
   * @param difference how the render differs from the golden, or null when it was not compared
   * @param nonFinite how many floats of the render are NaN or infinite
   * @param error why the case could not be rendered, or null
   * @param updated whether the golden was rewritten
   */
  public record Result(
      Case c, GoldenImages.Difference difference, int nonFinite, String error, boolean updated) {
    /** {@return whether the case rendered finite values that match its golden, or rewrote it} */
    public boolean passed() {
      return error == null
          && nonFinite == 0
          && (updated || difference != null && difference.matches());
    }
  }

  /**
   * All cases, and the drivers that rendered them and the goldens.
   *
   * @param results each case's result, in case order
   * @param driver the driver that rendered them
   * @param goldenDriver the driver that rendered the goldens, from {@link #DRIVER_FILE}
   */
  public record Report(List<Result> results, String driver, String goldenDriver) {
    /** {@return whether every case passed} */
    public boolean passed() {
      return results.stream().allMatch(Result::passed);
    }
  }

  /** The file at the folder's top that names the driver the goldens were rendered with. */
  public static final String DRIVER_FILE = "golden-driver.txt";

  private GoldenRun() {}

  /**
   * Trees under {@code dir} that have a scene (and a golden, unless updating), sorted.
   *
   * @param dir the folder to search
   * @param update whether a case without a golden is kept, to make one
   * @return the cases
   * @throws IOException when the folder cannot be listed
   */
  public static List<Case> discover(Path dir, boolean update) throws IOException {
    List<Case> cases = new ArrayList<>();
    try (Stream<Path> walk = Files.walk(dir)) {
      for (Path tree : walk.filter(p -> p.toString().endsWith(".tree")).sorted().toList()) {
        String name = tree.getFileName().toString().replaceFirst("\\.tree$", "");
        Path scene = tree.resolveSibling("scene.scene");
        Path golden = tree.resolveSibling("golden").resolve(name + ".png");
        if (Files.exists(scene) && (Files.exists(golden) || update))
          cases.add(new Case(name, tree, scene, golden));
      }
    }
    return cases;
  }

  /**
   * Renders every case under {@code dir} and compares it with its golden (or rewrites the golden),
   * writing an HTML report with the images and their differences.
   *
   * @param weaver the weaver, with its atom library
   * @param dir the folder of trees, scenes and goldens
   * @param update whether to rewrite the goldens
   * @param options size, frames, validation and weave options
   * @param reportDir where the report goes
   * @return the results
   * @throws IOException when a file cannot be read or written
   */
  public static Report run(
      Weaver weaver, Path dir, boolean update, RenderJob.Options options, Path reportDir)
      throws IOException {
    Files.createDirectories(reportDir);
    List<Result> results = new ArrayList<>();
    String driver = "";
    Path driverFile = dir.resolve(DRIVER_FILE);
    String goldenDriver =
        Files.exists(driverFile) ? Files.readString(driverFile).strip() : "(not recorded)";
    for (Case c : discover(dir, update)) {
      Diagnostics d = new Diagnostics();
      Path work = reportDir.resolve("work").resolve(c.name());
      RenderJob.Outcome o =
          RenderJob.render(
              weaver, c.tree(), c.scene(), (RenderJob.Reference) null, options, work, d);
      if (o == null) {
        StringBuilder why = new StringBuilder();
        for (Diagnostic x : d.list()) if (x.isError()) why.append(x.headline()).append('\n');
        results.add(new Result(c, null, 0, why.toString().strip(), false));
        continue;
      }
      driver = o.woven().driver();
      BufferedImage actual = o.woven().image().toBufferedImage(false);
      ImageIO.write(actual, "png", reportDir.resolve(c.name() + ".actual.png").toFile());
      int nonFinite = o.woven().image().nonFiniteCount();
      if (update) {
        // Any differing pixel rewrites the golden: an update makes it exactly what renders now.
        boolean changed =
            !Files.exists(c.golden())
                || GoldenImages.compare(GoldenImages.read(c.golden()), actual).maxDifference() > 0;
        if (changed) {
          Files.createDirectories(c.golden().getParent());
          ImageIO.write(actual, "png", c.golden().toFile());
        }
        results.add(new Result(c, null, nonFinite, null, changed));
        continue;
      }
      BufferedImage expected = GoldenImages.read(c.golden());
      GoldenImages.Difference diff = GoldenImages.compare(expected, actual);
      ImageIO.write(expected, "png", reportDir.resolve(c.name() + ".expected.png").toFile());
      ImageIO.write(
          GoldenImages.amplified(expected, actual),
          "png",
          reportDir.resolve(c.name() + ".difference.png").toFile());
      results.add(new Result(c, diff, nonFinite, null, false));
    }
    if (update && !driver.isEmpty())
      Files.writeString(driverFile, driver + "\n", StandardCharsets.UTF_8);
    Report report = new Report(results, driver, goldenDriver);
    Files.writeString(reportDir.resolve("index.html"), html(report), StandardCharsets.UTF_8);
    Files.writeString(reportDir.resolve("junit.xml"), junit(report), StandardCharsets.UTF_8);
    return report;
  }

  private static String html(Report r) {
    StringBuilder out =
        new StringBuilder(
            "<!doctype html><meta charset=utf-8><title>Golden images</title>\n"
                + "<style>body{font-family:sans-serif} img{image-rendering:pixelated;width:256px} td{vertical-align:top;padding:4px}"
                + " .fail{color:#b00} .pass{color:#070}</style>\n<h1>Golden images</h1>\n");
    out.append("<p>Rendered with ")
        .append(escape(r.driver()))
        .append("; goldens made with ")
        .append(escape(r.goldenDriver()))
        .append(".</p>\n<table>\n");
    out.append(
        "<tr><th>example</th><th>result</th><th>expected</th><th>actual</th><th>difference x16</th></tr>\n");
    for (Result x : r.results()) {
      String n = x.c().name();
      out.append("<tr><td>")
          .append(escape(n))
          .append("</td><td class=")
          .append(x.passed() ? "pass" : "fail")
          .append('>')
          .append(escape(summary(x)))
          .append("</td>");
      out.append("<td><img src='")
          .append(n)
          .append(".expected.png'></td><td><img src='")
          .append(n)
          .append(".actual.png'></td><td><img src='")
          .append(n)
          .append(".difference.png'></td></tr>\n");
    }
    return out.append("</table>\n").toString();
  }

  /**
   * One line per case, for the console and the reports.
   *
   * @param x a case's result
   * @return the line
   */
  public static String summary(Result x) {
    if (x.error() != null) return "error: " + x.error();
    String finite = x.nonFinite() == 0 ? "" : "; " + x.nonFinite() + " non-finite values";
    if (x.updated()) return "golden rewritten" + finite;
    if (x.difference() == null) return "golden unchanged" + finite;
    return (x.passed() ? "matches: " : "MISMATCH: ") + x.difference() + finite;
  }

  private static String junit(Report r) {
    long failures = r.results().stream().filter(x -> !x.passed()).count();
    StringBuilder out = new StringBuilder("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.append("<testsuite name=\"weaver golden\" tests=\"")
        .append(r.results().size())
        .append("\" failures=\"")
        .append(failures)
        .append("\" errors=\"0\" skipped=\"0\">\n");
    for (Result x : r.results()) {
      out.append("  <testcase classname=\"golden\" name=\"")
          .append(escape(x.c().name()))
          .append("\"");
      if (x.passed()) {
        out.append("/>\n");
      } else {
        out.append(">\n    <failure message=\"")
            .append(escape(summary(x)))
            .append("\"/>\n  </testcase>\n");
      }
    }
    return out.append("</testsuite>\n").toString();
  }

  private static String escape(String s) {
    return s.replace("&", "&amp;")
        .replace("<", "&lt;")
        .replace(">", "&gt;")
        .replace("\"", "&quot;")
        .replace("'", "&#39;");
  }
}
