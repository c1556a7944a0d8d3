#!/usr/bin/env python3
"""Mutation fuzz of every input weaver-render reads (Python 3 standard library only).

For each input (mesh, 2d and cube textures, the three uniform files, the
SPIR-V of every stage kind, the command line) a fixed list of mutants is
derived from a valid input: every header field set to 0, 1, -1, huge and
off-by-one values, the file cut at several points, extended, bytes flipped;
for SPIR-V also every scanner-relevant instruction's word count, opcode and
operands changed, and modules inflated with 100k decorations; for the
command line bad values, missing values and unknown options for every
option. Each mutant runs the binary under --validation and must:

  * end with a documented exit code (those a mutant may give are listed
    with it; most must give exactly 1, "bad input"), never a signal;
  * finish within FUZZ_TIMEOUT seconds (default 60): no hangs;
  * print no sanitizer report (the sanitizer build also exits 86);
  * for exit 1 print exactly one line, "weaver-render: error: ...", naming
    the mutated file; for exit 2 one such line and then the usage text.

The mutants are deterministic; FUZZ_SEED (default 1) picks the flipped
bytes and which of the less relevant SPIR-V mutants run. FUZZ_JOBS (default:
the CPU count) runs mutants in parallel. A failing mutant's file is kept in
the work folder and its command printed.

  fuzz_test.py --list
  fuzz_test.py --bin weaver-render --spv SPV_DIR --work WORK_DIR CASE...
"""
import concurrent.futures
import os
import random
import re
import struct
import subprocess
import sys

sys.dont_write_bytecode = True  # importing harness_test must not leave __pycache__/ in the source tree
import harness_test as ht  # noqa: E402
from harness_test import check  # noqa: E402

CASES = {}


def case(fn):
    CASES[fn.__name__] = fn
    return fn


SEED = int(os.environ.get("FUZZ_SEED", "1"))
TIMEOUT = float(os.environ.get("FUZZ_TIMEOUT", "60"))
JOBS = int(os.environ.get("FUZZ_JOBS", str(os.cpu_count() or 1)))

ERROR_LINE = "weaver-render: error: "
U32_MAX = 0xFFFFFFFF
VERTEX_BYTES = ht.VERTEX_BYTES  # from ../harness_interface.json, as are the file headers (ht.MESH, ...)


class Mutant:
    """early: must be rejected while the inputs are loaded, before any
    Vulkan object exists (no "device:" line); by default every mutant that
    must be rejected, except the few checks against device limits."""

    def __init__(self, label, data, allowed, early=None):
        self.label, self.data, self.allowed = label, data, frozenset(allowed)
        self.early = self.allowed == {1} if early is None else early


# ---------------------------------------------------------------- mutations

def le32(data, offset):
    return struct.unpack_from("<I", data, offset)[0]


def with_u32(data, offset, value):
    return data[:offset] + struct.pack("<I", value & U32_MAX) + data[offset + 4:]


def field_values(orig):
    """0, 1, -1, huge and off-by-one values for a u32 field, minus orig."""
    values = [0, 1, orig - 1, orig + 1, 0x7FFFFFFF, 0x80000000, U32_MAX, 0x10000000]
    out = []
    for v in values:
        v &= U32_MAX
        if v != orig and v not in out:
            out.append(v)
    return out


def field_mutants(data, fields, allowed):
    """fields: (name, byte offset) of u32 header fields."""
    for name, offset in fields:
        for v in field_values(le32(data, offset)):
            yield Mutant("%s=%#x" % (name, v), with_u32(data, offset, v), allowed)


def truncations(data, header, allowed):
    points = {0, 1, 4, 7, 8, header - 1, header, header + 1, len(data) // 2, len(data) - 4, len(data) - 1}
    for p in sorted(x for x in points if 0 <= x < len(data)):
        yield Mutant("truncate@%d" % p, data[:p], allowed)


def extensions(data, allowed):
    yield Mutant("extend+1", data + b"\0", allowed)
    yield Mutant("extend+4", data + b"\0" * 4, allowed)
    yield Mutant("extend+48xff", data + b"\xff" * 48, allowed)
    yield Mutant("extend+copy", data + data, allowed)


def byte_flips(data, rng, count, lo, hi, allowed):
    """count distinct bytes in [lo, hi), each XORed with a non-zero byte."""
    for pos in sorted(rng.sample(range(lo, hi), min(count, hi - lo))):
        x = rng.randrange(1, 256)
        yield Mutant("flip@%d^%#04x" % (pos, x), data[:pos] + bytes([data[pos] ^ x]) + data[pos + 1:], allowed)


def common_mutants(data, fmt, rng, payload_allowed, flips=12):
    """Header fields, magic, cuts and extensions (all must be rejected:
    exit 1), then flips in the payload, which may still be valid.
    fmt: the file's ht.FileFormat."""
    must = {1}
    header, last = fmt.header_bytes, len(fmt.magic) - 1
    out = list(field_mutants(data, fmt.fields, must))
    out += [Mutant("magic[0]^0x01", bytes([data[0] ^ 1]) + data[1:], must),
            Mutant("magic[%d]^0x40" % last, data[:last] + bytes([data[last] ^ 0x40]) + data[last + 1:], must),
            Mutant("empty", b"", must)]
    out += list(truncations(data, header, must))
    out += list(extensions(data, must))
    out += list(byte_flips(data, rng, flips, header, len(data), payload_allowed))
    return out


# ----------------------------------------------------------------- SPIR-V

# Instructions the harness's own scanner reads (inputs.c); everything else
# is checked by SPIRV-Tools only.
OP_ENTRY_POINT, OP_DECORATE, OP_MEMBER_DECORATE = 15, 71, 72
SCANNED_OPS = {15, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 32, 43, 50, 54, 56, 59, 71, 72}


def words_of(data):
    return list(struct.unpack("<%dI" % (len(data) // 4), data))


def bytes_of(words):
    return struct.pack("<%dI" % len(words), *[w & U32_MAX for w in words])


def instructions(words):
    i = 5
    while i < len(words):
        wc = words[i] >> 16
        yield i, wc, words[i] & 0xFFFF
        i += max(wc, 1)


def inflated(words, op, count, make):
    """words with `count` instructions make(k) inserted before the first
    instruction with opcode op, or None if there is none."""
    for i, wc, o in instructions(words):
        if o == op:
            first = make(words[i:i + wc], 0)
            pack = struct.Struct("<%dI" % len(first)).pack
            extra = b"".join(pack(*make(words[i:i + wc], k)) for k in range(count))
            return bytes_of(words[:i]) + extra + bytes_of(words[i:])
    return None


def inflation_mutants(words, count):
    """Modules made huge by repeating decorations: the scanner's work must
    stay near-linear (a hang here is a failure). Each names struct members
    or ids that do not exist, so SPIRV-Tools rejects the module."""
    member = inflated(words, OP_MEMBER_DECORATE, count,
                      lambda ins, k: [5 << 16 | OP_MEMBER_DECORATE, ins[1], 1000 + k, 35, 16 * k])
    decorate = inflated(words, OP_DECORATE, count,
                        lambda ins, k: [4 << 16 | OP_DECORATE, words[3] - 1, 6, 16 + k])  # ArrayStride
    return [Mutant("%d distinct OpMemberDecorate Offset" % count, member, {1}),
            Mutant("%d OpDecorate ArrayStride" % count, decorate, {1})]


def spirv_mutants(data, rng, may_pass, others):
    """Header words, cuts, extensions, inflated modules, and per instruction
    its word count, opcode and each operand. Every mutant of an instruction
    the scanner reads runs; of the rest (names, function bodies, checked by
    SPIRV-Tools only) a seeded sample of `others`."""
    words = words_of(data)
    bound = words[3]
    must = {1}
    head = []
    for name, index in (("magic", 0), ("version", 1), ("bound", 3), ("schema", 4)):
        for v in field_values(words[index]):
            m = list(words)
            m[index] = v
            ok = name == "bound" and v > bound and v <= (1 << 22)  # a larger bound is still valid
            head.append(Mutant("%s=%#x" % (name, v), bytes_of(m), may_pass if ok else must))
    head.append(Mutant("generator=0", bytes_of([0 if k == 2 else w for k, w in enumerate(words)]), may_pass))
    head += list(truncations(data, 20, must))
    head += [Mutant("truncate@%d" % (len(data) - 4), data[:-4], must)]  # drops the last OpFunctionEnd
    head += list(extensions(data, must))
    head += [m for m in inflation_mutants(words, 100000) if m.data is not None]

    scanned, other = [], []
    for i, wc, op in instructions(words):
        target = scanned if op in SCANNED_OPS else other
        for v in sorted({0, wc - 1, wc + 1, 0xFFFF} - {wc, -1, 0x10000}):
            m = list(words)
            m[i] = v << 16 | op
            target.append(Mutant("word %d (op %d) wc=%d" % (i, op, v), bytes_of(m), may_pass))
        for v in (0, 0xFFFF):
            m = list(words)
            m[i] = wc << 16 | v
            target.append(Mutant("word %d (op %d) opcode=%d" % (i, op, v), bytes_of(m), may_pass))
        for k in range(i + 1, min(i + wc, len(words))):
            for v in sorted({0, U32_MAX, (words[k] + 1) & U32_MAX, bound} - {words[k]}):
                m = list(words)
                m[k] = v
                target.append(Mutant("word %d (op %d operand %d)=%#x" % (k, op, k - i, v), bytes_of(m), may_pass))
    picked = sorted(rng.sample(range(len(other)), min(others, len(other))))
    return head + scanned + [other[k] for k in picked]


# ----------------------------------------------------------------- runner

class Scenario:
    """A valid render: its input files and how they become arguments."""

    def __init__(self, ctx, files, make_args):
        self.ctx = ctx
        self.paths = {name: (ctx.write(name, data) if isinstance(data, bytes) else data)
                      for name, data in files.items()}
        self.make_args = make_args

    def args(self, **replace):
        paths = dict(self.paths)
        paths.update(replace)
        return self.make_args(paths)


def scan_only(ctx):
    version = subprocess.run([ctx.binary, "--version"], stdout=subprocess.PIPE).stdout.decode()
    return "scan-only" in version


def judge(rc, out, err, allowed, named=None, message=None, early=False):
    """Returns what is wrong with one run, or None."""
    if rc < 0:
        return "killed by signal %d" % -rc
    if ht.SANITIZER_REPORT.search(err):
        return "sanitizer report"
    if rc not in allowed:
        return "exit %d, expected %s" % (rc, " or ".join(map(str, sorted(allowed))))
    lines = err.splitlines()
    if rc == 0:
        if err:
            return "exit 0 with stderr output"
        if ht.OUTPUT["nonfinite"] not in out and "usage:" not in out and "weaver-render " not in out:
            return "exit 0 without the result lines"
    elif rc == 1:
        if len(lines) != 1 or not lines[0].startswith(ERROR_LINE):
            return "exit 1 without exactly one \"%s...\" line" % ERROR_LINE
        if named is not None and named not in lines[0]:
            return "exit 1 message does not name %s" % named
        if early and ht.OUTPUT["device"] in out:
            return "rejected only after the Vulkan device was created, not by the input checks"
    elif rc == 2:
        if len(lines) < 2 or not lines[0].startswith(ERROR_LINE) or not lines[1].startswith("usage: "):
            return "exit 2 without one error line followed by the usage text"
    elif rc == 5:
        if not lines or not re.fullmatch(r"weaver-render: error: \d+ validation message\(s\)", lines[-1]):
            return "exit 5 without the validation count line"
    elif not lines or not lines[-1].startswith(ERROR_LINE):
        return "exit %d without a \"%s...\" line" % (rc, ERROR_LINE)
    if message is not None and not re.search(message, err + out):
        return "output lacks /%s/" % message
    return None


def run_binary(ctx, args, timeout=None):
    """(rc, stdout, stderr), or None on a hang (timeout: FUZZ_TIMEOUT)."""
    try:
        p = subprocess.run([ctx.binary] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           timeout=timeout or TIMEOUT)
    except subprocess.TimeoutExpired:
        return None
    return p.returncode, p.stdout.decode(errors="replace"), p.stderr.decode(errors="replace")


def run_mutant(ctx, scenario, target, index, mutant):
    stem, ext = os.path.splitext(target)
    path = ctx.write("%s.m%04d%s" % (stem, index, ext), mutant.data)
    out = ctx.path("o%04d.img" % index)
    args = scenario.args(**{target: path}) + ["--out", out, "--validation"]
    result = run_binary(ctx, args)
    problem = ("hang: no exit within %gs" % TIMEOUT if result is None
               else judge(*result, mutant.allowed, named=path, early=mutant.early))
    if problem is None:
        for p in (path, out):
            if os.path.exists(p):
                os.remove(p)
    rc = None if result is None else result[0]
    detail = "" if result is None else result[2][-2000:]
    return mutant.label, rc, problem, " ".join([ctx.binary] + args), detail


def parallel(fn, items):
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, JOBS)) as pool:
        return list(pool.map(fn, items))


def fuzz(ctx, scenario, target, mutants):
    """Runs every mutant of the file `target` of `scenario`; fails listing
    every mutant that misbehaved."""
    print("%s: %d mutants (FUZZ_SEED=%d)" % (target, len(mutants), SEED))
    results = parallel(lambda im: run_mutant(ctx, scenario, target, *im), list(enumerate(mutants)))
    outcomes, failures = {}, []
    for label, rc, problem, cmd, detail in results:
        outcomes[rc] = outcomes.get(rc, 0) + 1
        if problem:
            failures.append("%s: %s\n  %s\n  %s" % (label, problem, cmd, detail.replace("\n", "\n  ")))
    print("%s: exit code -> mutants: %s" % (target, sorted(outcomes.items(), key=str)))
    check(not failures, "%d of %d mutants of %s misbehaved:\n%s" % (len(failures), len(mutants), target,
                                                                    "\n".join(failures)))


# -------------------------------------------------------------- scenarios

def quad_scenario(ctx):
    v, i = ht.quad(0.5)
    return Scenario(ctx, {"mesh.bin": ht.mesh_bytes(v, i), "vert": ctx.shader("quad.vert"),
                          "frag": ctx.shader("const.frag")},
                    lambda p: ["--vert", p["vert"], "--frag", p["frag"], "--mesh", p["mesh.bin"],
                               "--width", "8", "--height", "8"])


def ubo_scenario(ctx):
    v, i = ht.quad(0.5)
    vs, fs = ht.ubo_inputs(ctx)
    with open(vs, "rb") as f_vs, open(fs, "rb") as f_fs:
        files = {"vs.bin": f_vs.read(), "fs.bin": f_fs.read()}
    files.update({"mesh.bin": ht.mesh_bytes(v, i), "ubo.vert.spv": ctx.shader("ubo.vert"),
                  "ubo.frag.spv": ctx.shader("ubo.frag")})
    return Scenario(ctx, files,
                    lambda p: ["--vert", p["ubo.vert.spv"], "--frag", p["ubo.frag.spv"], "--mesh", p["mesh.bin"],
                               "--vs-uniforms", p["vs.bin"], "--fs-uniforms", p["fs.bin"],
                               "--width", "8", "--height", "8"])


def texture_scenario(ctx, frag, kind, binding, tex):
    """The texture file is named KIND.tex ("2d.tex", "cube.tex")."""
    v, i = ht.quad(0.5)
    name = kind + ".tex"
    return Scenario(ctx, {"mesh.bin": ht.mesh_bytes(v, i), "tex.vert.spv": ctx.shader("tex.vert"),
                          frag + ".spv": ctx.shader(frag), name: tex},
                    lambda p: ["--vert", p["tex.vert.spv"], "--frag", p[frag + ".spv"], "--mesh", p["mesh.bin"],
                               "--texture", "%d:%s:%s" % (binding, kind, p[name]),
                               "--width", "8", "--height", "8"])


def tex2d_scenario(ctx):
    return texture_scenario(ctx, "tex2d.frag", "2d", 2, ht.tex_bytes(8, 8, 1, ht.quadrant_texel))


def cube_scenario(ctx):
    return texture_scenario(ctx, "cube.frag", "cube", 3, ht.tex_bytes(4, 4, 6, lambda layer, x, y: ht.FACES[layer]))


def shadow_scenario(ctx):
    ground_v, ground_i = ht.quad(0.9)
    occ_v, occ_i = ht.quad(0.1, -0.2, -0.2, 0.2, 0.2, base=4)
    light = ht.mat4_cols([(1, 0, 0, 0), (0, 1, 0, 0), (0.8, 0, 1, 0), (0, 0, 0, 1)])
    return Scenario(ctx, {"mesh.bin": ht.mesh_bytes(ground_v + occ_v, ground_i + occ_i),
                          "vs.bin": ht.floats_bytes(ht.IDENTITY + light), "shadow.bin": ht.floats_bytes(light),
                          "vert": ctx.shader("shadowmain.vert"), "frag": ctx.shader("shadowmain.frag"),
                          "shadow.vert.spv": ctx.shader("shadow.vert")},
                    lambda p: ["--vert", p["vert"], "--frag", p["frag"], "--mesh", p["mesh.bin"],
                               "--vs-uniforms", p["vs.bin"], "--shadow-vert", p["shadow.vert.spv"],
                               "--shadow-uniforms", p["shadow.bin"], "--shadow-size", "16",
                               "--shadow-binding", "2", "--width", "8", "--height", "8"])


def read(path):
    with open(path, "rb") as f:
        return f.read()


def check_scenario(ctx, scenario):
    """The unmutated scenario renders cleanly: mutants start from valid input."""
    result = run_binary(ctx, scenario.args() + ["--out", ctx.path("base.img"), "--validation"])
    check(result is not None and result[0] == 0 and not result[2],
          "the unmutated scenario fails: %s" % (result,))


# ------------------------------------------------------------ file cases

@case
def fuzz_mesh(ctx):
    scenario = quad_scenario(ctx)
    check_scenario(ctx, scenario)
    rng = random.Random(SEED)
    v, i = ht.quad(0.5)
    data = ht.mesh_bytes(v, i)
    index_at = ht.MESH.header_bytes + len(v) * VERTEX_BYTES
    mutants = common_mutants(data, ht.MESH, rng, {0, 1}, flips=16)
    mutants += [
        Mutant("index=vertexCount", with_u32(data, index_at, len(v)), {1}),
        Mutant("last index=-1", with_u32(data, len(data) - 4, U32_MAX), {1}),
        Mutant("4 indices, sizes consistent", ht.mesh_bytes(v, i[:4]), {1}),
        Mutant("0 indices, sizes consistent", ht.mesh_bytes(v, []), {1}),
        Mutant("0 vertices, sizes consistent", ht.mesh_bytes([], i), {1}),
        Mutant("one extra unused vertex", ht.mesh_bytes(v + v[:1], i), {0}),
        Mutant("huge counts, header only", ht.MESH.header(U32_MAX, 0xFFFFFFFC), {1}),
    ]
    fuzz(ctx, scenario, "mesh.bin", mutants)


def texture_mutants(data, rng):
    tex = ht.TEXTURE
    mutants = common_mutants(data, tex, rng, {0})
    # All three sizes at once: products that overflow 64 bits must not
    # wrap around to the file's real size.
    for w, h, layers in ((0x80000000, 0x80000000, 1), (0x40000000, 0x40000000, 6), (U32_MAX, U32_MAX, 1),
                         (U32_MAX, U32_MAX, 6), (0x40000000, 0x40000000, 0x40000000)):
        header = tex.header(w, h, layers)
        mutants.append(Mutant("%#x x %#x x %#x, header only" % (w, h, layers), header, {1}))
        mutants.append(Mutant("%#x x %#x x %#x, full payload" % (w, h, layers), header + data[tex.header_bytes:], {1}))
    return mutants


@case
def fuzz_texture_2d(ctx):
    scenario = tex2d_scenario(ctx)
    check_scenario(ctx, scenario)
    data = ht.tex_bytes(8, 8, 1, ht.quadrant_texel)
    mutants = texture_mutants(data, random.Random(SEED))
    payload = data[ht.TEXTURE.header_bytes:]
    mutants += [Mutant("16x4, sizes consistent", ht.TEXTURE.header(16, 4, 1) + payload, {0}),
                Mutant("2 layers, sizes consistent", ht.TEXTURE.header(8, 4, 2) + payload, {1})]
    fuzz(ctx, scenario, "2d.tex", mutants)


@case
def fuzz_texture_cube(ctx):
    scenario = cube_scenario(ctx)
    check_scenario(ctx, scenario)
    data = ht.tex_bytes(4, 4, 6, lambda layer, x, y: ht.FACES[layer])
    mutants = texture_mutants(data, random.Random(SEED))
    payload = data[ht.TEXTURE.header_bytes:]
    mutants += [Mutant("8x2 faces, sizes consistent", ht.TEXTURE.header(8, 2, 6) + payload, {1}),
                Mutant("1 layer, sizes consistent", ht.TEXTURE.header(8, 12, 1) + payload, {1})]
    fuzz(ctx, scenario, "cube.tex", mutants)


def uniform_mutants(data, block, rng):
    """block: the bytes the shader's uniform block reads."""
    must = {1}
    out = [Mutant("empty", b"", must)]
    out += [Mutant("truncate@%d" % p, data[:p], must) for p in sorted({1, 4, block // 2, block - 1}) if p < block]
    out += [Mutant("exactly the block", data[:block], {0}),
            Mutant("extend+1", data + b"\0", {0}),
            Mutant("extend to 65536 (maxUniformBufferRange)", data + bytes(65536 - len(data)), {0}),
            # Checked against the device's limit, so after device creation.
            Mutant("extend to 65537", data + bytes(65537 - len(data)), must, early=False),
            Mutant("extend to 16 MiB", data + bytes((16 << 20) - len(data)), must, early=False)]
    out += list(byte_flips(data, rng, 6, 0, len(data), {0}))
    return out


@case
def fuzz_uniforms(ctx):
    rng = random.Random(SEED)
    scenario = ubo_scenario(ctx)
    check_scenario(ctx, scenario)
    # Block extents of ubo.vert and ubo.frag (see err_uniform_too_small).
    fuzz(ctx, scenario, "vs.bin", uniform_mutants(read(scenario.paths["vs.bin"]), 80, rng))
    fuzz(ctx, scenario, "fs.bin", uniform_mutants(read(scenario.paths["fs.bin"]), 124, rng))
    scenario = shadow_scenario(ctx)
    check_scenario(ctx, scenario)
    fuzz(ctx, scenario, "shadow.bin", uniform_mutants(read(scenario.paths["shadow.bin"]), 64, rng))


# ----------------------------------------------------------- SPIR-V cases

def fuzz_shader(ctx, scenario, target, others=60):
    """A mutant that stays valid SPIR-V may render (0) or upset the
    validation layer (5); one that is not must be rejected (1)."""
    mutants = spirv_mutants(read(scenario.paths[target]), random.Random(SEED), {0, 1, 5}, others)
    if scan_only(ctx):
        # Without SPIRV-Tools only the structural scan stands between a
        # mutant and the driver, which may reject it (3): no crash, though.
        for m in mutants:
            m.allowed = frozenset({0, 1, 3, 5})
    fuzz(ctx, scenario, target, mutants)


@case
def fuzz_spirv_vertex(ctx):
    scenario = ubo_scenario(ctx)
    check_scenario(ctx, scenario)
    fuzz_shader(ctx, scenario, "ubo.vert.spv")


@case
def fuzz_spirv_fragment(ctx):
    scenario = ubo_scenario(ctx)
    check_scenario(ctx, scenario)
    fuzz_shader(ctx, scenario, "ubo.frag.spv")


@case
def fuzz_spirv_samplers(ctx):
    for scenario, target in ((tex2d_scenario(ctx), "tex2d.frag.spv"), (cube_scenario(ctx), "cube.frag.spv")):
        check_scenario(ctx, scenario)
        fuzz_shader(ctx, scenario, target, others=30)


@case
def fuzz_spirv_shadow(ctx):
    scenario = shadow_scenario(ctx)
    check_scenario(ctx, scenario)
    fuzz_shader(ctx, scenario, "shadow.vert.spv")


# ------------------------------------------------------------- arguments

BAD_INTEGERS = ["", "-1", "+1", " ", " 5", "5 ", "0x10", "1e3", "12x", "4294967296", "18446744073709551617",
                "99999999999999999999999", "nan"]


def argument_mutants(ctx, scenario):
    """(label, args, exit code, message regex) for the whole command line."""
    base = scenario.args() + ["--out", ctx.path("args.img")]
    out = []
    for opt, lo, hi in (("--width", 1, 16384), ("--height", 1, 16384), ("--frames", 1, 1000000),
                        ("--shadow-size", 1, 16384), ("--shadow-binding", 0, 1023)):
        values = BAD_INTEGERS + ([str(lo - 1)] if lo > 0 else []) + [str(hi + 1)]
        for v in values:
            out.append(("%s %r" % (opt, v), base + [opt, v], 2,
                        re.escape("%s: expected an integer in [%d, %d]" % (opt, lo, hi))))
    for v in ["", "1,2,3", "1,2,3,4,5", "a,b,c,d", "1e999,0,0,0", "1,,2,3", ",,,", "1;2;3;4", "1,2,3,4,"]:
        out.append(("--clear %r" % v, base + ["--clear", v], 2, "--clear: expected R,G,B,A floats"))
    tex_dir = ctx.path("a-directory")
    os.makedirs(tex_dir, exist_ok=True)
    for v, rc, msg in (("", 2, "expected BINDING:2d:FILE"), (":", 2, "expected BINDING"), ("2:", 2, "expected BINDING"),
                       ("2:2d:", 2, "expected BINDING"), (":2d:x", 2, "bad binding"),
                       ("12345678901234567:2d:x", 2, "bad binding"), ("1024:2d:x", 2, r"in \[0, 1023\]"),
                       ("-1:2d:x", 2, "expected an integer"), ("2:3d:x", 2, "kind must be 2d or cube"),
                       ("2:2D:x", 2, "kind must be"), ("2:cubemap:x", 2, "kind must be"),
                       ("2:2d:" + ctx.path("missing.tex"), 1, "cannot open texture"),
                       ("2:2d:" + tex_dir, 1, "is not a regular file"),
                       ("2:2d:/dev/null", 1, "is not a regular file")):
        out.append(("--texture %r" % v, base + ["--texture", v], rc, msg))
    many = []
    for k in range(17):
        many += ["--texture", "%d:2d:%s" % (k + 3, ctx.path("missing.tex"))]
    out.append(("17 textures", base + many, 2, "at most 16 textures"))
    for v, rc, msg in (("", 2, "expected an integer"), ("gpu", 2, "expected an integer"), ("-1", 2, "expected"),
                       ("1024", 2, r"\[0, 1023\]"), ("9", 4, "--device 9: only"), ("any", 0, "device: "),
                       ("lavapipe", 0, "device: ")):
        out.append(("--device %r" % v, base + ["--device", v], rc, msg))
    for opt in ("--vert", "--frag", "--mesh", "--out", "--vs-uniforms", "--fs-uniforms", "--texture", "--shadow-vert",
                "--shadow-uniforms", "--shadow-size", "--shadow-binding", "--width", "--height", "--frames", "--clear",
                "--timings", "--device"):
        out.append(("%s without a value" % opt, base + [opt], 2, re.escape(opt) + " needs a value"))
    for arg, msg in (("--", "unknown option"), ("-", "unexpected argument"), ("--wdth", "unknown option"),
                     ("-w", "unexpected argument"), ("--WIDTH", "unknown option"), ("width", "unexpected argument"),
                     ("--width=8", "unknown option"), ("", "unexpected argument")):
        out.append(("argument %r" % arg, base + [arg], 2, re.escape(msg)))
    for opt in ("--vert", "--frag", "--mesh", "--out"):
        args = scenario.args() + ["--out", ctx.path("args.img")]
        at = args.index(opt)
        out.append(("no %s" % opt, args[:at] + args[at + 2:], 2, "missing required option " + re.escape(opt)))
    for extra in (["--shadow-vert", ctx.shader("shadow.vert")], ["--shadow-uniforms", ctx.path("x")],
                  ["--shadow-size", "64"], ["--shadow-binding", "2"]):
        out.append(("only %s" % extra[0], base + extra, 2, "needs both --shadow-vert and --shadow-binding"))
    empty = ctx.write("empty.bin", b"")
    for opt, msg in (("--mesh", "not a mesh file"), ("--vert", "bad SPIR-V: too short"),
                     ("--frag", "bad SPIR-V: too short"), ("--vs-uniforms", "uniform file is empty"),
                     ("--fs-uniforms", "uniform file is empty")):
        out.append(("%s empty file" % opt, base + [opt, empty], 1, re.escape(empty) + ": " + msg))
    for opt in ("--mesh", "--vert", "--frag", "--vs-uniforms"):
        out.append(("%s ''" % opt, base + [opt, ""], 1, "cannot open"))
        out.append(("%s directory" % opt, base + [opt, tex_dir], 1, "is not a regular file"))
    out.append(("--out into a missing folder", base + ["--out", ctx.path("no/such/dir.img")], 1, "cannot write image"))
    out.append(("--out a directory", base + ["--out", tex_dir], 1, "cannot write image"))
    out.append(("--timings a directory", base + ["--timings", tex_dir], 1, "cannot write timings"))
    out.append(("--width 16384 --height 1", base + ["--width", "16384", "--height", "1"], 0, "nonfinite: 0"))
    out.append(("--help", base + ["--help"], 0, "usage: weaver-render"))
    out.append(("--version", ["--version"], 0, r"weaver-render \d"))
    return out


@case
def fuzz_arguments(ctx):
    scenario = quad_scenario(ctx)
    check_scenario(ctx, scenario)
    mutants = argument_mutants(ctx, scenario)
    print("command line: %d mutants" % len(mutants))

    def one(m):
        label, args, rc, message = m
        args = ["--validation"] + args  # first: a value-less last option must not take it
        result = run_binary(ctx, args)
        problem = "hang" if result is None else judge(*result, {rc}, message=message)
        return label, problem, " ".join(repr(a) for a in [ctx.binary] + args), "" if result is None else result[2]
    failures = ["%s: %s\n  %s\n  %s" % r for r in parallel(one, mutants) if r[1]]
    check(not failures, "%d of %d argument mutants misbehaved:\n%s" % (len(failures), len(mutants),
                                                                       "\n".join(failures)))


# ------------------------------------------------ regressions: fixed bugs
# Each reproduces, in its smallest form, a bug that the fuzz cases above
# found or that was found while writing them (the commit says which).

def expect_rejected(ctx, args, rc, message, early=True, timeout=None):
    """The run ends with rc, one error line matching message, and (early)
    before any Vulkan object exists."""
    result = run_binary(ctx, ["--validation"] + args, timeout)
    check(result is not None, "no exit within %gs: %s" % (timeout or TIMEOUT, args))
    problem = judge(*result, {rc}, message=message, early=early)
    check(problem is None, "%s\n%s\nstdout:\n%s\nstderr:\n%s" % (problem, args, result[1], result[2]))
    return result


@case
def regress_integer_leading_space(ctx):
    """strtoull skips white space, so " 5" was 5 while "5 " was an error;
    integers are now decimal digits only."""
    base = quad_scenario(ctx).args() + ["--out", ctx.path("o.img")]
    for opt, value in (("--width", " 5"), ("--frames", "\t2"), ("--device", " 0"), ("--width", " +5")):
        expect_rejected(ctx, base + [opt, value], 2, re.escape(opt) + ": expected an integer")
    expect_rejected(ctx, base + ["--texture", " 2:2d:x.tex"], 2, "--texture: expected an integer")


@case
def regress_texture_size_overflow(ctx):
    """width*height*layers*16 wrapped around 2^64: a 20-byte file claiming
    2^31 x 2^31 texels (or a 2^30 cube) passed the size check, to be caught
    only by the device limits, after Vulkan started."""
    for name, kind, frag, binding, (w, h, layers) in (
            ("wrap2d.tex", "2d", "tex2d.frag", 2, (0x80000000, 0x80000000, 1)),
            ("wrapcube.tex", "cube", "cube.frag", 3, (0x40000000, 0x40000000, 6))):
        tex = ctx.write(name, ht.TEXTURE.header(w, h, layers))
        args = ["--vert", ctx.shader("tex.vert"), "--frag", ctx.shader(frag),
                "--mesh", quad_scenario(ctx).paths["mesh.bin"], "--out", ctx.path("o.img"),
                "--texture", "%d:%s:%s" % (binding, kind, tex)]
        expect_rejected(ctx, args, 1, re.escape(tex) + ": size mismatch: header %dx%dx%d needs more than 2\\^64 bytes"
                        % (w, h, layers))


@case
def regress_spirv_message_printable(ctx):
    """spirv-val's message quotes the entry point name; with its terminator
    overwritten by 0xFF bytes the name ran into the interface ids, and the
    raw bytes (a carriage return among them) split the one-line message."""
    scenario = shadow_scenario(ctx)
    words = words_of(read(scenario.paths["shadow.vert.spv"]))
    entry = next(i for i, wc, op in instructions(words) if op == OP_ENTRY_POINT)
    name_end = next(k for k in range(entry + 3, len(words)) if b"\0" in struct.pack("<I", words[k]))
    words[name_end] = U32_MAX
    bad = ctx.write("name.spv", bytes_of(words))
    _, _, err = expect_rejected(ctx, scenario.args(**{"shadow.vert.spv": bad}) + ["--out", ctx.path("o.img")], 1,
                                re.escape(bad) + r": bad SPIR-V: .*main\\xff\\xff\\xff\\xff")
    check(all(0x20 <= ord(c) < 0x7F for c in err.rstrip("\n")), "message has unprintable characters: %r" % err)


def nested_scenario(ctx, spv, fs_bytes):
    v, i = ht.quad(0.5)
    return ["--vert", ctx.shader("quad.vert"), "--frag", spv, "--mesh", ctx.write("mesh.bin", ht.mesh_bytes(v, i)),
            "--fs-uniforms", ctx.write("fs.bin", bytes(fs_bytes)), "--out", ctx.path("o.img"),
            "--width", "8", "--height", "8"]


@case
def regress_uniform_extent_overflow(ctx):
    """The block extent of nested arrays, (len-1)*stride + element, wrapped
    around 2^64: lengths 4294443041 and strides 2147745808 (multiples of 16,
    which spirv-val accepts) gave 1028 bytes for a block the shader reads
    gigabytes into. Extents now saturate, and the block is implausible."""
    good = ctx.shader("nested.frag")
    result = run_binary(ctx, ["--validation"] + nested_scenario(ctx, good, 132))
    check(result is not None and judge(*result, {0}) is None, "nested.frag with 132 bytes: %s" % (result,))
    expect_rejected(ctx, nested_scenario(ctx, good, 131), 1, "131 bytes, but .* declares a 132-byte uniform block")
    words = words_of(read(good))
    for i, wc, op in instructions(words):
        if op == OP_DECORATE and words[i + 2] == 6:  # ArrayStride
            words[i + 3] = 2147745808
        if op == 43 and wc == 4 and words[i + 3] == 3:  # OpConstant 3, both array lengths
            words[i + 3] = 4294443041
    wrapped = ctx.write("wrapped.spv", bytes_of(words))
    expect_rejected(ctx, nested_scenario(ctx, wrapped, 1028), 1,
                    re.escape(wrapped) + ": bad SPIR-V: uniform block at binding 1 has implausible size")


@case
def regress_many_member_decorations(ctx):
    """Member decorations were kept in a list searched linearly for each
    new one: a module with half a million of them (10 MB) took a minute and
    a half to reject. They are now sorted once and binary-searched."""
    scenario = ubo_scenario(ctx)
    words = words_of(read(scenario.paths["ubo.frag.spv"]))
    big = ctx.write("big.spv", inflation_mutants(words, 500000)[0].data)
    # About 1 s (5 s under the sanitizers); the quadratic scan took 90 s.
    expect_rejected(ctx, scenario.args(**{"ubo.frag.spv": big}) + ["--out", ctx.path("o.img")], 1,
                    re.escape(big) + ": bad SPIR-V: ", timeout=30)


if __name__ == "__main__":
    sys.exit(ht.main(CASES))
