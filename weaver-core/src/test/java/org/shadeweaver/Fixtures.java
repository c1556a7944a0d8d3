package org.shadeweaver;

import java.util.ArrayList;
import java.util.List;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.emit.Profile;
import org.shadeweaver.search.SearchOrder;
import org.shadeweaver.source.Diagnostic;
import org.shadeweaver.source.SourceFile;

/** Shared test inputs: the standard library, libraries from inline atom text, weaving shortcuts. */
public final class Fixtures {
  private static AtomLibrary standard;

  private Fixtures() {}

  public static synchronized AtomLibrary standard() {
    if (standard == null) {
      AtomLibrary.Loaded loaded = AtomLibrary.standard();
      if (loaded.hasErrors()) throw new AssertionError("standard library: " + loaded.diagnostics());
      standard = loaded.library();
    }
    return standard;
  }

  /** The standard library plus one atom file per text (named test1.atom, test2.atom, ...). */
  public static AtomLibrary.Loaded withAtoms(boolean withStandard, String... texts) {
    List<SourceFile> files = new ArrayList<>();
    for (int i = 0; i < texts.length; i++)
      files.add(new SourceFile("test" + (i + 1) + ".atom", texts[i]));
    return AtomLibrary.fromSources(List.of(), files, withStandard);
  }

  /** A library that must load cleanly. */
  public static AtomLibrary library(String... texts) {
    AtomLibrary.Loaded loaded = withAtoms(true, texts);
    if (loaded.hasErrors()) throw new AssertionError("library: " + messages(loaded.diagnostics()));
    return loaded.library();
  }

  public static WeaveResult weave(AtomLibrary library, String tree) {
    return weave(library, tree, Profile.GLSL110, SearchOrder.PAPER);
  }

  public static WeaveResult weave(
      AtomLibrary library, String tree, Profile profile, SearchOrder order) {
    return new Weaver(library)
        .weave(WeaveRequest.of("test.tree", tree).withProfile(profile).withOrder(order));
  }

  /** Weaves and fails the test on any error. */
  public static WeaveResult woven(AtomLibrary library, String tree) {
    WeaveResult r = weave(library, tree);
    if (!r.succeeded()) throw new AssertionError("weave failed: " + messages(r.diagnostics()));
    return r;
  }

  public static String messages(List<Diagnostic> diagnostics) {
    StringBuilder out = new StringBuilder();
    for (Diagnostic d : diagnostics) out.append('\n').append(d.format());
    return out.toString();
  }
}
