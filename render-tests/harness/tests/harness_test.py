#!/usr/bin/env python3
"""End-to-end tests for weaver-render (Python 3 standard library only).

Each case generates its input files, runs the binary (always under
--validation, so any validation message fails the case with exit code 5)
and checks exit code, messages and output pixels.

  harness_test.py --list
  harness_test.py --bin weaver-render --spv SPV_DIR --work WORK_DIR CASE...
"""
import argparse
import json
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import time

CASES = {}


def case(fn):
    CASES[fn.__name__] = fn
    return fn


class Failure(Exception):
    pass


class Skip(Exception):
    pass


SKIP_RC = 77  # CTest's SKIP_RETURN_CODE


def check(cond, msg):
    if not cond:
        raise Failure(msg)


# Text AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer print
# for a report; any occurrence fails a case even if the exit code matched.
SANITIZER_REPORT = re.compile(r"(AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|runtime error:)")


# ------------------------------------------------------- harness interface

# The vertex layout, bindings, file headers, timings file and output lines,
# generated from render-tests/src/main/java/org/shadeweaver/render/
# HarnessInterface.java (as is src/harness_interface.h, which the C includes).
INTERFACE_JSON = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "harness_interface.json")
with open(INTERFACE_JSON) as _f:
    INTERFACE = json.load(_f)


class FileFormat:
    """A binary file header of harness_interface.json: a magic, then u32 fields."""

    def __init__(self, spec):
        self.magic = spec["magic"].encode("ascii")
        self.header_bytes = spec["header_bytes"]
        self.fields = [(f["name"], f["offset"]) for f in spec["fields"]]  # (name, byte offset)
        self.spec = spec

    def header(self, *values):
        """The header with one value per field."""
        assert len(values) == len(self.fields), "%d fields" % len(self.fields)
        return self.magic + struct.pack("<%dI" % len(values), *values)

    def values(self, data):
        return struct.unpack_from("<%dI" % len(self.fields), data, len(self.magic))

    def wrong_magic(self, version):
        """The magic with another version character (WVMESH1 -> WVMESH2)."""
        name = self.magic.rstrip(b"\0")
        return name[:-1] + version.encode("ascii") + self.magic[len(name):]


MESH = FileFormat(INTERFACE["files"]["mesh"])
TEXTURE = FileFormat(INTERFACE["files"]["texture"])
IMAGE = FileFormat(INTERFACE["files"]["image"])
VERTEX_FLOATS = INTERFACE["vertex"]["floats"]
VERTEX_BYTES = INTERFACE["vertex"]["stride"]
TEXEL_BYTES = TEXTURE.spec["texel_bytes"]
PIXEL_BYTES = IMAGE.spec["pixel_bytes"]
TIMINGS = INTERFACE["files"]["timings"]
OUTPUT = INTERFACE["output_lines"]  # stdout line prefixes: "device: ", ...
CONTROL = INTERFACE["control"]  # --control lines: "load ", "captured ", ...


# ------------------------------------------------------------ file writers

def vertex(pos, normal=(0.0, 0.0, 1.0), tangent=(1.0, 0.0, 0.0, 1.0), uv=(0.0, 0.0)):
    """One vertex's floats, each attribute at its place in the harness's layout."""
    values = {"position": pos, "normal": normal, "tangent": tangent, "texcoord": uv}
    out = [0.0] * VERTEX_FLOATS
    for a in INTERFACE["vertex"]["attributes"]:
        v, at = list(values[a["name"]]), a["offset"] * VERTEX_FLOATS // VERTEX_BYTES
        assert len(v) == a["components"], a["name"]
        out[at:at + len(v)] = v
    return out


def quad(z, x0=-1.0, y0=-1.0, x1=1.0, y1=1.0, base=0, **attrs):
    """Axis-aligned quad; uv (0,0) at (x0,y0), which is the top-left corner
    on screen because Vulkan's NDC y points down."""
    verts = [vertex((x0, y0, z), uv=(0, 0), **attrs), vertex((x1, y0, z), uv=(1, 0), **attrs),
             vertex((x1, y1, z), uv=(1, 1), **attrs), vertex((x0, y1, z), uv=(0, 1), **attrs)]
    idx = [base + i for i in (0, 1, 2, 0, 2, 3)]
    return verts, idx


def mesh_bytes(verts, indices):
    out = bytearray(MESH.header(len(verts), len(indices)))
    for v in verts:
        assert len(v) == VERTEX_FLOATS
        out += struct.pack("<%df" % VERTEX_FLOATS, *v)
    out += struct.pack("<%dI" % len(indices), *indices)
    return bytes(out)


def tex_bytes(width, height, layers, texel):
    """texel(layer, x, y) -> (r, g, b, a); rows top to bottom."""
    out = bytearray(TEXTURE.header(width, height, layers))
    for layer in range(layers):
        for y in range(height):
            for x in range(width):
                out += struct.pack("<4f", *texel(layer, x, y))
    return bytes(out)


def floats_bytes(values):
    return struct.pack("<%df" % len(values), *values)


def mat4_cols(cols):
    """std140 mat4: four columns of four floats."""
    flat = []
    for c in cols:
        assert len(c) == 4
        flat += list(c)
    return flat


IDENTITY = mat4_cols([(1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1)])


def read_image(path):
    with open(path, "rb") as f:
        data = f.read()
    check(len(data) >= IMAGE.header_bytes, "image shorter than its header")
    magic = data[:len(IMAGE.magic)]
    check(magic == IMAGE.magic, "bad image magic %r" % magic)
    w, h = IMAGE.values(data)
    check(len(data) == IMAGE.header_bytes + w * h * PIXEL_BYTES,
          "image is %d bytes, header says %dx%d" % (len(data), w, h))
    return w, h, data


def pixel(img, x, y):
    w, h, data = img
    return struct.unpack_from("<4f", data, IMAGE.header_bytes + (y * w + x) * PIXEL_BYTES)


def expect_pixel(img, x, y, want, tol=0.0):
    got = pixel(img, x, y)
    ok = all(abs(g - e) <= tol for g, e in zip(got, want))
    check(ok, "pixel (%d,%d) = %s, expected %s (tol %g)" % (x, y, got, tuple(want), tol))


# ------------------------------------------------------------------ runner

class Ctx:
    def __init__(self, binary, spv, work):
        self.binary, self.spv, self.work = binary, spv, work

    def path(self, name):
        return os.path.join(self.work, name)

    def write(self, name, data):
        p = self.path(name)
        with open(p, "wb") as f:
            f.write(data)
        return p

    def shader(self, name):
        return os.path.join(self.spv, name + ".spv")

    def run(self, args, rc=0, message=None, validation=True, env=None):
        cmd = [self.binary] + list(args) + (["--validation"] if validation else [])
        full_env = dict(os.environ)
        full_env.update(env or {})
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=full_env, timeout=100)
        out, err = p.stdout.decode(errors="replace"), p.stderr.decode(errors="replace")
        desc = "command: %s\nstdout:\n%s\nstderr:\n%s" % (" ".join(cmd), out, err)
        check(p.returncode >= 0, "killed by signal %d\n%s" % (-p.returncode, desc))
        check(not SANITIZER_REPORT.search(err), "sanitizer report\n" + desc)
        check(p.returncode == rc, "exit code %d, expected %d\n%s" % (p.returncode, rc, desc))
        if message is not None:
            check(re.search(message, err), "stderr lacks /%s/\n%s" % (message, desc))
        if rc == 0:
            check(re.search("^" + re.escape(OUTPUT["device"]) + r".+ \(driver \d+\.\d+\.\d+, api \d+\.\d+\.\d+\)$",
                            out, re.M), "no device line\n" + desc)
            check(OUTPUT["nonfinite"] + "0\n" in out, "non-finite pixels or no count\n" + desc)
            check(err == "", "unexpected stderr\n" + desc)
        elif rc in (1, 2):
            check(err.startswith("weaver-render: error: "), "message not in the standard form\n" + desc)
        print(desc)
        return out, err

    def render(self, vert, frag, verts, indices, extra=(), out="out.img", rc=0, message=None, **kw):
        mesh = self.write("mesh.bin", mesh_bytes(verts, indices))
        args = ["--vert", self.shader(vert), "--frag", self.shader(frag), "--mesh", mesh,
                "--out", self.path(out)] + list(extra)
        stdout, _ = self.run(args, rc=rc, message=message, **kw)
        return read_image(self.path(out)) if rc == 0 else None


# --------------------------------------------------------- rendering cases

CONST = (0.25, 0.5, 0.75, 1.0)


@case
def const_quad(ctx):
    v, i = quad(0.5)
    img = ctx.render("quad.vert", "const.frag", v, i, ["--width", "40", "--height", "24"])
    check(img[0] == 40 and img[1] == 24, "size %dx%d" % img[:2])
    for y in range(24):
        for x in range(40):
            expect_pixel(img, x, y, CONST)


@case
def image_header(ctx):
    # Odd, non-square sizes catch row pitch and width/height mix-ups.
    v, i = quad(0.5, x0=-1, x1=0)  # left half only
    img = ctx.render("quad.vert", "const.frag", v, i, ["--width", "37", "--height", "19"])
    w, h, data = img
    check((w, h) == (37, 19), "header says %dx%d" % (w, h))
    check(data[:IMAGE.header_bytes] == IMAGE.header(37, 19), "header fields")
    expect_pixel(img, 0, 0, CONST)
    expect_pixel(img, 17, 18, CONST)
    expect_pixel(img, 36, 0, (0, 0, 0, 1))  # default clear colour
    expect_pixel(img, 20, 18, (0, 0, 0, 1))


QUADRANTS = [(1.0, 0.0, 0.0, 1.0), (0.0, 1.0, 0.0, 0.5), (0.0, 0.0, 1.0, 0.25), (0.5, 0.5, 0.5, 1.0)]


def quadrant_texel(layer, x, y):
    return QUADRANTS[(y // 4) * 2 + (x // 4)]


@case
def textured_2d(ctx):
    tex = ctx.write("q.tex", tex_bytes(8, 8, 1, quadrant_texel))
    v, i = quad(0.5)
    img = ctx.render("tex.vert", "tex2d.frag", v, i, ["--texture", "2:2d:" + tex, "--width", "64", "--height", "64"])
    # uv*2 over 64 px: one texture copy per 32 px, one quadrant per 16 px.
    tl, tr, bl, br = QUADRANTS
    for (x, y, want) in [(8, 8, tl), (24, 8, tr), (8, 24, bl), (24, 24, br),
                         (40, 8, tl), (56, 40, tr), (40, 56, bl), (56, 56, br)]:
        expect_pixel(img, x, y, want, tol=1e-6)


FACES = [(1.0, 0.0, 0.0, 1.0), (0.0, 1.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0),
         (1.0, 1.0, 0.0, 1.0), (0.0, 1.0, 1.0, 1.0), (1.0, 0.0, 1.0, 1.0)]


@case
def cube_map(ctx):
    tex = ctx.write("c.tex", tex_bytes(4, 4, 6, lambda layer, x, y: FACES[layer]))
    v, i = quad(0.5)
    img = ctx.render("tex.vert", "cube.frag", v, i, ["--texture", "3:cube:" + tex, "--width", "96", "--height", "16"])
    for face in range(6):
        expect_pixel(img, face * 16 + 8, 8, FACES[face], tol=1e-6)


def ubo_inputs(ctx, fs_floats=None):
    # VS { mat4 mvp; vec3 offset; float scale; }: scale x,y by 0.5, shift x by +0.25.
    mvp = mat4_cols([(0.5, 0, 0, 0), (0, 0.5, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1)])
    vs = ctx.write("vs.bin", floats_bytes(mvp + [0.25, 0.0, 0.0, 1.0]))
    # FS { vec4 tint; vec3 weights; float bias; float arr[3] (stride 16); mat3 m (col stride 16) }
    if fs_floats is None:
        fs_floats = ([0.5, 0.25, 1.0, 0.5] + [0.5, 1.0, 0.25, 0.25] +
                     [1.0, 0, 0, 0, 2.0, 0, 0, 0, 0.125, 0, 0, 0] +
                     [9, 9, 9, 0, 0.0625, 0.125, 0.25, 0, 7, 7, 7, 0])
    fs = ctx.write("fs.bin", floats_bytes(fs_floats))
    return vs, fs


@case
def uniforms_both_stages(ctx):
    vs, fs = ubo_inputs(ctx)
    v, i = quad(0.5, normal=(0.0, 0.0, 1.0), tangent=(1.0, 0.0, 0.0, -1.0))
    img = ctx.render("ubo.vert", "ubo.frag", v, i,
                     ["--vs-uniforms", vs, "--fs-uniforms", fs, "--width", "64", "--height", "64",
                      "--clear", "0.125,0.25,0.375,1"])
    want = (0.4375, 0.5, 1.125, 0.5)
    clear = (0.125, 0.25, 0.375, 1.0)
    # Quad spans NDC x [-0.375, 0.625] -> pixels [20, 52); y [-0.5, 0.5] -> [16, 48).
    expect_pixel(img, 40, 32, want, tol=1e-6)
    expect_pixel(img, 50, 20, want, tol=1e-6)  # only inside because of vs.offset
    expect_pixel(img, 18, 32, clear)           # only outside because of vs.offset
    expect_pixel(img, 40, 10, clear)
    expect_pixel(img, 0, 0, clear)


def shadow_scene(ctx, out="out.img", frames=None):
    ground_v, ground_i = quad(0.9)
    occ_v, occ_i = quad(0.1, -0.2, -0.2, 0.2, 0.2, base=4)
    # Light: oblique projection x' = x + 0.8 z, so the occluder's shadow on
    # the ground lands 0.64 to the left of it.
    light = mat4_cols([(1, 0, 0, 0), (0, 1, 0, 0), (0.8, 0, 1, 0), (0, 0, 0, 1)])
    vs = ctx.write("vs.bin", floats_bytes(IDENTITY + light))
    sh = ctx.write("shadow.bin", floats_bytes(light))
    extra = ["--vs-uniforms", vs, "--shadow-vert", ctx.shader("shadow.vert"), "--shadow-uniforms", sh,
             "--shadow-size", "128", "--shadow-binding", "2", "--width", "64", "--height", "64"]
    if frames:
        extra += ["--frames", str(frames)]
    return ctx.render("shadowmain.vert", "shadowmain.frag", ground_v + occ_v, ground_i + occ_i, extra, out=out)


@case
def shadow_prepass(ctx):
    img = shadow_scene(ctx)
    lit, shadowed = (1.0, 1.0, 1.0, 1.0), (0.25, 0.25, 0.25, 1.0)
    expect_pixel(img, 11, 32, shadowed)  # ground at x=-0.64: behind the occluder from the light
    expect_pixel(img, 11, 5, lit)        # same column, outside the shadow's y range
    expect_pixel(img, 3, 32, lit)        # ground left of the shadow
    expect_pixel(img, 32, 32, lit)       # the occluder itself
    expect_pixel(img, 45, 32, lit)       # ground right of the occluder


@case
def frames_timings(ctx):
    v, i = quad(0.5)
    timings = ctx.path("t.txt")
    ctx.render("quad.vert", "const.frag", v, i, ["--frames", "5", "--timings", timings, "--width", "16",
                                                 "--height", "16"])
    with open(timings) as f:
        lines = f.read().splitlines()
    check(len(lines) == 6, "expected 6 lines, got %r" % lines)
    cpu = []
    number = r"(\d+\.\d{%d})" % TIMINGS["decimals"]
    for n, line in enumerate(lines[:5]):
        m = re.fullmatch(r"%s (\d+) %s %s %s (%s|%s)" % (
            re.escape(TIMINGS["frame"]), re.escape(TIMINGS["cpu"]), number, re.escape(TIMINGS["gpu"]),
            re.escape(TIMINGS["no_gpu"]), number), line)
        check(m and int(m.group(1)) == n, "bad timing line %r" % line)
        cpu.append(float(m.group(2)))
    m = re.fullmatch(re.escape(TIMINGS["median"]) + " " + number, lines[5])
    check(m, "bad median line %r" % lines[5])
    check(abs(float(m.group(1)) - sorted(cpu)[2]) < 1e-5, "median %s of %s" % (m.group(1), cpu))


@case
def determinism(ctx):
    shadow_scene(ctx, out="a.img", frames=2)
    shadow_scene(ctx, out="b.img")
    with open(ctx.path("a.img"), "rb") as a, open(ctx.path("b.img"), "rb") as b:
        check(a.read() == b.read(), "two runs differ")


@case
def validation_message_exit_5(ctx):
    """A deliberate interface mismatch (vec2 out, vec4 in at location 0)
    must be reported by the layer, counted, and turned into exit code 5."""
    _, fs = ubo_inputs(ctx)
    v, i = quad(0.5)
    mesh = ctx.write("mesh.bin", mesh_bytes(v, i))
    ctx.run(["--vert", ctx.shader("tex.vert"), "--frag", ctx.shader("ubo.frag"), "--fs-uniforms", fs,
             "--mesh", mesh, "--out", ctx.path("o.img")], rc=5,
            message=r"(?s)validation error: .*location 0.*1 validation message")


# ------------------------------------------------------- malformed inputs

def basic_args(ctx, mesh=None, vert="quad.vert", frag="const.frag"):
    if mesh is None:
        v, i = quad(0.5)
        mesh = ctx.write("mesh.bin", mesh_bytes(v, i))
    return ["--vert", ctx.shader(vert), "--frag", ctx.shader(frag), "--mesh", mesh, "--out", ctx.path("o.img")]


@case
def err_missing_file(ctx):
    missing = ctx.path("does-not-exist.bin")
    ctx.run(basic_args(ctx, mesh=missing), rc=1, message=re.escape(missing) + ".*No such file")


@case
def err_truncated_mesh(ctx):
    v, i = quad(0.5)
    data = mesh_bytes(v, i)
    mesh = ctx.write("short.bin", data[:-5])
    ctx.run(basic_args(ctx, mesh=mesh), rc=1, message=re.escape(mesh) + ": truncated")


@case
def err_wrong_magic(ctx):
    v, i = quad(0.5)
    mesh = ctx.write("magic.bin", MESH.wrong_magic("2") + mesh_bytes(v, i)[len(MESH.magic):])
    ctx.run(basic_args(ctx, mesh=mesh), rc=1, message=re.escape(mesh) + ": not a mesh file")
    tex = ctx.write("magic.tex", TEXTURE.wrong_magic("9") + tex_bytes(8, 8, 1, quadrant_texel)[len(TEXTURE.magic):])
    ctx.run(basic_args(ctx, vert="tex.vert", frag="tex2d.frag") + ["--texture", "2:2d:" + tex], rc=1,
            message=re.escape(tex) + ": not a texture file")


@case
def err_texture_size_mismatch(ctx):
    data = tex_bytes(8, 8, 1, quadrant_texel)
    tex = ctx.write("big.tex", TEXTURE.header(8, 9, 1) + data[TEXTURE.header_bytes:])
    ctx.run(basic_args(ctx, vert="tex.vert", frag="tex2d.frag") + ["--texture", "2:2d:" + tex], rc=1,
            message=re.escape(tex) + ": size mismatch")
    cube = ctx.write("layers.tex", tex_bytes(4, 4, 1, quadrant_texel))
    ctx.run(basic_args(ctx, vert="tex.vert", frag="cube.frag") + ["--texture", "3:cube:" + cube], rc=1,
            message=re.escape(cube) + ": cube texture needs 6 layer")


@case
def err_bad_spirv(ctx):
    text = ctx.write("text.spv", b"#version 450\nvoid main() {}\n")
    ctx.run(basic_args(ctx) [:2] + ["--frag", text] + basic_args(ctx)[4:], rc=1,
            message=re.escape(text) + ": bad SPIR-V")
    with open(ctx.shader("const.frag"), "rb") as f:
        good = f.read()
    # Cut mid-instruction: the scanner must notice rather than read past the end.
    cut = ctx.write("cut.spv", good[:len(good) // 2 // 4 * 4 + 4])
    ctx.run(["--vert", ctx.shader("quad.vert"), "--frag", cut] + basic_args(ctx)[4:], rc=1,
            message=re.escape(cut) + ": bad SPIR-V")


@case
def err_wrong_stage(ctx):
    ctx.run(basic_args(ctx, vert="const.frag"), rc=1, message="bad SPIR-V: no vertex entry point")


@case
def err_undeclared_texture_binding(ctx):
    tex = ctx.write("q.tex", tex_bytes(8, 8, 1, quadrant_texel))
    ctx.run(basic_args(ctx) + ["--texture", "5:2d:" + tex], rc=1,
            message=re.escape(tex) + ": supplies binding 5, but neither .* declares it")


@case
def err_missing_binding(ctx):
    ctx.run(basic_args(ctx, vert="tex.vert", frag="tex2d.frag"), rc=1,
            message=r"tex2d\.frag\.spv: declares a sampler2D at binding 2, but no input supplies it")
    ctx.run(basic_args(ctx, vert="ubo.vert", frag="ubo.frag"), rc=1,
            message=r"ubo\.vert\.spv: declares a uniform block at binding 0")


@case
def err_texture_kind_mismatch(ctx):
    cube = ctx.write("c.tex", tex_bytes(4, 4, 6, lambda layer, x, y: FACES[layer]))
    ctx.run(basic_args(ctx, vert="tex.vert", frag="tex2d.frag") + ["--texture", "2:cube:" + cube], rc=1,
            message="supplies a samplerCube at binding 2, but .* declares a sampler2D")


@case
def err_uniform_too_small(ctx):
    vs, _ = ubo_inputs(ctx)
    fs = ctx.write("fs_short.bin", bytes(120))  # the block's extent is 124 bytes
    ctx.run(basic_args(ctx, vert="ubo.vert", frag="ubo.frag") + ["--vs-uniforms", vs, "--fs-uniforms", fs],
            rc=1, message=re.escape(fs) + ": 120 bytes, but .* declares a 124-byte uniform block at binding 1")


@case
def err_bad_index(ctx):
    v, i = quad(0.5)
    mesh = ctx.write("idx.bin", mesh_bytes(v, i[:-1] + [4]))
    ctx.run(basic_args(ctx, mesh=mesh), rc=1, message="index 5 is 4 but there are only 4 vertices")


@case
def err_unknown_option(ctx):
    _, err = ctx.run(basic_args(ctx) + ["--frobnicate"], rc=2, message='unknown option "--frobnicate"')
    check("usage: weaver-render" in err, "no usage text")


@case
def err_usage(ctx):
    ctx.run(basic_args(ctx)[2:], rc=2, message="missing required option --vert")
    ctx.run(basic_args(ctx) + ["--width", "12x"], rc=2, message="--width: expected an integer")
    ctx.run(basic_args(ctx) + ["--clear", "1,2,3"], rc=2, message="--clear")
    ctx.run(basic_args(ctx) + ["--texture", "2:3d:x.tex"], rc=2, message="kind must be 2d or cube")
    ctx.run(basic_args(ctx) + ["--shadow-binding", "3"], rc=2, message="needs both --shadow-vert")
    ctx.run(basic_args(ctx) + ["--frames"], rc=2, message="--frames needs a value", validation=False)


@case
def err_device_index(ctx):
    ctx.run(basic_args(ctx) + ["--device", "9"], rc=4, message=r"--device 9: only \d+ device")


@case
def err_validation_layer_missing(ctx):
    empty = ctx.path("no-layers")
    os.makedirs(empty, exist_ok=True)
    # VK_LAYER_PATH replaces the loader's explicit-layer search path.
    ctx.run(basic_args(ctx), rc=4, message="VK_LAYER_KHRONOS_validation is not installed",
            env={"VK_LAYER_PATH": empty, "VK_ADD_LAYER_PATH": ""})


@case
def fuzz_inputs_no_crash(ctx):
    """Truncations and random corruptions of every input kind must end in
    a clean exit code, never a signal."""
    rng = random.Random(int(os.environ.get("FUZZ_SEED", "1234")))
    v, i = quad(0.5)
    mesh = mesh_bytes(v, i)
    tex = tex_bytes(8, 8, 1, quadrant_texel)
    with open(ctx.shader("tex2d.frag"), "rb") as f:
        spv = f.read()
    def corrupt(data):
        d = bytearray(data)
        if rng.random() < 0.5:
            return bytes(d[:rng.randrange(len(d))])
        for _ in range(rng.randint(1, 4)):
            # Headers matter most, but corrupt anywhere now and then.
            pos = rng.randrange(min(len(d), 64) if rng.random() < 0.7 else len(d))
            d[pos] = rng.randrange(256)
        return bytes(d)
    version = subprocess.run([ctx.binary, "--version"], stdout=subprocess.PIPE).stdout.decode()
    # Without SPIRV-Tools a module that survives the structural scan reaches
    # the driver, which may reject it (exit 3); it still must not crash us.
    spirv_rc = (0, 1) if "spirv-tools" in version else (0, 1, 3)
    print(version.strip())
    outcomes = {}
    for n in range(int(os.environ.get("FUZZ_ITERATIONS", "60"))):
        which = n % 3
        m = ctx.write("f.bin", corrupt(mesh) if which == 0 else mesh)
        t = ctx.write("f.tex", corrupt(tex) if which == 1 else tex)
        s = ctx.write("f.spv", corrupt(spv) if which == 2 else spv)
        args = ["--vert", ctx.shader("tex.vert"), "--frag", s, "--mesh", m, "--out", ctx.path("o.img"),
                "--texture", "2:2d:" + t, "--width", "8", "--height", "8"]
        cmd = [ctx.binary] + args
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=100)
        check(p.returncode >= 0, "signal %d on iteration %d: %s" % (-p.returncode, n, p.stderr.decode(errors="replace")))
        check(not SANITIZER_REPORT.search(p.stderr.decode(errors="replace")),
              "sanitizer report on iteration %d: %s" % (n, p.stderr.decode(errors="replace")))
        allowed = spirv_rc if which == 2 else (0, 1)
        check(p.returncode in allowed, "exit %d on iteration %d: %s" % (p.returncode, n, p.stderr.decode(errors="replace")))
        key = (("mesh", "texture", "spirv")[which], p.returncode)
        outcomes[key] = outcomes.get(key, 0) + 1
    print("outcomes (input, exit code): count", sorted(outcomes.items()))


@case
def window_preview(ctx):
    """--window under a virtual X server: N frames, then the same image as
    headless. Skipped without GLFW support or xvfb-run."""
    version = subprocess.run([ctx.binary, "--version"], stdout=subprocess.PIPE).stdout.decode()
    xvfb = shutil.which("xvfb-run")
    if "preview: glfw" not in version or not xvfb:
        raise Skip("needs a GLFW build and xvfb-run (%s)" % version.strip())
    v, i = quad(0.5)
    mesh = ctx.write("mesh.bin", mesh_bytes(v, i))
    base = ["--vert", ctx.shader("quad.vert"), "--frag", ctx.shader("const.frag"), "--mesh", mesh,
            "--width", "32", "--height", "32", "--validation"]
    p = subprocess.run([xvfb, "-a", ctx.binary] + base + ["--out", ctx.path("w.img"), "--window", "--frames", "3"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=100)
    err = p.stderr.decode(errors="replace")
    check(p.returncode == 0, "window run exit %d: %s" % (p.returncode, err))
    check(not SANITIZER_REPORT.search(err), "sanitizer report in the window run: " + err)
    ctx.run(base[:-1] + ["--out", ctx.path("h.img")])
    with open(ctx.path("w.img"), "rb") as a, open(ctx.path("h.img"), "rb") as b:
        check(a.read() == b.read(), "window and headless images differ")


def srgb_byte(linear):
    """The sRGB transfer function on [0, 1], as an 8-bit value."""
    v = min(max(linear, 0.0), 1.0)
    v = v * 12.92 if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055
    return round(v * 255)


def read_line(proc, prefix, seconds=60):
    """The next stdout line of proc starting with prefix (others are skipped)."""
    deadline = time.time() + seconds
    while time.time() < deadline:
        line = proc.stdout.readline().decode(errors="replace")
        if not line:
            break
        if line.startswith(prefix):
            return line[len(prefix):].strip()
    raise Failure("no %r line from the --control run" % prefix)


def expect_capture(ctx, proc, name, headless):
    """Captures the window and checks it against the headless image within 1/255."""
    proc.stdin.write((CONTROL["capture"] + ctx.path(name) + "\n").encode())
    proc.stdin.flush()
    got = read_line(proc, CONTROL["captured"]).rsplit(" ", 1)
    check(got[0] == ctx.path(name), "captured %r, asked for %r" % (got[0], ctx.path(name)))
    shot, want = read_image(ctx.path(name)), read_image(headless)
    check(shot[:2] == want[:2], "capture is %dx%d, render %dx%d" % (shot[:2] + want[:2]))
    encode = srgb_byte if got[1] == "srgb" else (lambda v: round(min(max(v, 0.0), 1.0) * 255))
    for y in range(want[1]):
        for x in range(want[0]):
            s, w = pixel(shot, x, y), pixel(want, x, y)
            for c in range(3):
                check(abs(round(s[c] * 255) - encode(w[c])) <= 1,
                      "capture pixel (%d,%d) %s, render %s (%s)" % (x, y, s, w, got[1]))


@case
def window_control(ctx):
    """--window --control under a virtual X server: the window's own read-back
    equals the headless render within 1/255; a load replaces the inputs and
    redraws; quit writes --out of the last load. Skipped as window_preview."""
    version = subprocess.run([ctx.binary, "--version"], stdout=subprocess.PIPE).stdout.decode()
    xvfb = shutil.which("xvfb-run")
    if "preview: glfw" not in version or not xvfb:
        raise Skip("needs a GLFW build and xvfb-run (%s)" % version.strip())
    v, i = quad(0.5)
    mesh = ctx.write("mesh.bin", mesh_bytes(v, i))
    tex = ctx.write("t.tex", tex_bytes(4, 4, 1, lambda l, x, y: (x / 3.0, y / 3.0, 0.5, 1.0)))
    first = ["--vert", ctx.shader("quad.vert"), "--frag", ctx.shader("const.frag"), "--mesh", mesh,
             "--width", "16", "--height", "16"]
    second = ["--vert", ctx.shader("tex.vert"), "--frag", ctx.shader("tex2d.frag"), "--mesh", mesh,
              "--texture", "2:2d:" + tex, "--width", "16", "--height", "16"]
    ctx.run(first + ["--out", ctx.path("h1.img")])
    ctx.run(second + ["--out", ctx.path("h2.img")])
    with open(ctx.path("second.args"), "w") as f:
        f.write("\n".join(second + ["--out", ctx.path("w.img")]) + "\n")
    cmd = [xvfb, "-a", ctx.binary] + first + ["--out", ctx.path("w.img"), "--window", "--control", "--validation"]
    proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        check(read_line(proc, CONTROL["loaded"]) == "command-line", "first load not acknowledged")
        expect_capture(ctx, proc, "c1.img", ctx.path("h1.img"))
        proc.stdin.write((CONTROL["load"] + ctx.path("second.args") + "\n").encode())
        proc.stdin.flush()
        check(read_line(proc, CONTROL["loaded"]) == ctx.path("second.args"), "load not acknowledged")
        expect_capture(ctx, proc, "c2.img", ctx.path("h2.img"))
        proc.stdin.write((CONTROL["quit"] + "\n").encode())
        proc.stdin.flush()
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    err = err.decode(errors="replace")
    check(proc.returncode == 0, "--control run exit %d: %s" % (proc.returncode, err))
    check(not SANITIZER_REPORT.search(err), "sanitizer report in the --control run: " + err)
    with open(ctx.path("w.img"), "rb") as a, open(ctx.path("h2.img"), "rb") as b:
        check(a.read() == b.read(), "--out after quit differs from the headless render of the last load")


def main(cases=CASES):
    """Command line shared with fuzz_test.py, which passes its own cases."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--bin")
    ap.add_argument("--spv")
    ap.add_argument("--work")
    ap.add_argument("cases", nargs="*")
    a = ap.parse_args()
    if a.list:
        print("\n".join(cases))
        return 0
    failed = skipped = 0
    for name in a.cases or list(cases):
        work = os.path.join(a.work, name)
        shutil.rmtree(work, ignore_errors=True)
        os.makedirs(work)
        try:
            cases[name](Ctx(os.path.abspath(a.bin), a.spv, work))
            print("PASS", name)
        except Skip as e:
            print("SKIP %s: %s" % (name, e))
            skipped += 1
        except (Failure, subprocess.TimeoutExpired) as e:
            print("FAIL %s: %s" % (name, e))
            failed += 1
    return 1 if failed else SKIP_RC if skipped else 0


if __name__ == "__main__":
    sys.exit(main())
