package org.shadeweaver.cli;

import java.util.concurrent.Callable;
import org.shadeweaver.atoms.Atom;
import org.shadeweaver.atoms.AtomLibrary;
import org.shadeweaver.atoms.Global;
import org.shadeweaver.atoms.Port;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.ParentCommand;

/** {@code weaver atoms}: every loaded atom with its interface and where it is defined. */
@Command(
    name = "atoms",
    mixinStandardHelpOptions = true,
    description = "List every loaded atom: name, params, returns, globals, file:line.")
final class AtomsCommand implements Callable<Integer> {
  @ParentCommand WeaverCommand parent;
  @Mixin Options options;

  @picocli.CommandLine.Option(
      names = "--markdown",
      description = "Print the catalogue as Markdown (docs/atoms.md is the standard library's).")
  boolean markdown;

  @Override
  public Integer call() {
    Report report = new Report(parent.err);
    AtomLibrary library = options.load(report);
    if (library == null) return report.finish();
    if (markdown) {
      parent.out.print(org.shadeweaver.atoms.AtomCatalogue.markdown(library));
      parent.out.flush();
      return report.finish();
    }
    for (Atom a : library.atoms()) {
      parent.out.println(
          a.name()
              + (a.isCoercion() ? "  (coercion, cost " + a.cost() + ")" : "")
              + "  "
              + a.position());
      for (Port p : a.params()) {
        parent.out.println(
            "  param    "
                + p.name()
                + ":"
                + p.type()
                + (p.defaultGlobal() == null ? "" : " = " + p.defaultGlobal()));
      }
      for (Port r : a.returns()) parent.out.println("  return   " + r.name() + ":" + r.type());
      for (Global g : a.globals()) {
        parent.out.println(
            "  " + String.format("%-8s", g.kind().directive()) + " " + g.name() + ":" + g.type());
      }
    }
    parent.out.flush();
    return report.finish();
  }
}
