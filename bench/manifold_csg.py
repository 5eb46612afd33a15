#!/usr/bin/env python3
"""bench/manifold_csg.py — builds the solid of an OpenSCAD `.csg` file with Manifold (PyPI
manifold3d), for the Manifold column of bench/samples.sh.

Usage: manifold_csg.py MODEL.csg [-o OUT.off] [--reps N] [--base-dir DIR] [--threads N]
                       [--compare REF.off]

Prints one JSON object on stdout:
  {"status": "ok", "cpu": s, "wall": s, "cpu_runs": [...], "wall_runs": [...],
   "triangles": n, "vertices": n, "volume": v, "manifold3d": "x.y.z", "threads": n}
   (+ with --compare: "ref_volume", "rel_volume_diff" = (V − V_ref)/V_ref, and when REF loads
   as a manifold "rel_sym_diff" = (vol(solid − ref) + vol(ref − solid))/V_ref)
or {"status": "n/a", "reason": "..."} (exit 0) when the tree holds something Manifold cannot
build the same way (the reason names the node), and exit 1 on a malformed file.

What is timed: the walk of the parsed tree — building every primitive, every boolean, hull,
extrusion, offset — and `to_mesh64()` of the result (Manifold evaluates its CSG tree lazily, so
the mesh call is where the booleans run). Not timed: Python start-up, `import manifold3d`, reading
and parsing the `.csg` text, reading imported mesh files (read once, before the clock starts),
and writing -o. Times are medians over --reps builds in this one process (each build starts from
the parsed tree again; Manifold keeps no result cache between them).

Threads: the Python module links oneTBB statically and has no switch for its parallelism, but
oneTBB sizes its pool from the process's CPU affinity mask; --threads 1 (the default) pins this
process to one CPU before the module is imported, so every parallel loop runs on one thread.
`cpu` is process CPU time (all threads), `wall` is perf_counter time.

Tessellation follows OpenSCAD 2021.01 (the rules bspcsg's compiler/geom reproduces):
fragments = fn > 0 ? max(fn, 3) : ceil(max(min(360/fa, 2·π·r/fs), 5)) (3 below r = 2^-20);
circle points at 360·i/n degrees with exact-degree sin/cos; sphere as (n+1)/2 rings at polar
angles 180·(i+0.5)/rings, capped by two n-gons; cylinder on a circle of max(r1, r2)'s fragments;
linear_extrude slices from OpenSCAD's helix/diagonal rules (or `slices`); rotate_extrude with
max(floor(fragments(max x − min x)·|angle|/360), 1) segments; offset(r) with Clipper's arc
tolerance |r|·(1 − cos(180°/fragments)). Cylinder, extrusions, circles, squares and offsets use
Manifold's own constructors with those segment counts (Manifold's circle starts at angle 0 as
OpenSCAD's does; full rotate_extrude is turned by 180° so its rings sit where OpenSCAD's do), so
the inputs have OpenSCAD's triangle counts; only vertex rounding may differ in the last bits.
"""
import json
import math
import os
import re
import sys
import time

# ---------------------------------------------------------------------------------------------
# Parsing (not timed): the .csg text → a tree of Node(name, args, children).


class CsgError(Exception):
    """A malformed .csg file."""


class Unsupported(Exception):
    """A node that Manifold cannot build the same way (the sample is reported as n/a)."""


class Node:
    __slots__ = ("name", "args", "children", "line")

    def __init__(self, name, args, children, line):
        self.name, self.args, self.children, self.line = name, args, children, line


_TOKEN = re.compile(r"""
    (?P<ws>\s+|//[^\n]*|/\*.*?\*/)
  | (?P<num>[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)
  | (?P<str>"(?:[^"\\]|\\.)*")
  | (?P<id>\$?[A-Za-z_][A-Za-z0-9_]*)
  | (?P<punct>[()\[\]{},;=%#!*])
""", re.VERBOSE | re.DOTALL)


def Tokenize(text):
    pos, line, out = 0, 1, []
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m:
            raise CsgError("%d: unexpected character %r" % (line, text[pos]))
        kind = m.lastgroup
        if kind != "ws":
            out.append((kind, m.group(), line))
        line += m.group().count("\n")
        pos = m.end()
    out.append(("eof", "", line))
    return out


class Parser:
    def __init__(self, text):
        self.toks, self.i = Tokenize(text), 0

    def Peek(self):
        return self.toks[self.i]

    def Take(self, want=None):
        tok = self.toks[self.i]
        if want is not None and tok[1] != want:
            raise CsgError("%d: expected %r, found %r" % (tok[2], want, tok[1]))
        self.i += 1
        return tok

    def File(self):
        nodes = []
        while self.Peek()[0] != "eof":
            node = self.Statement()
            if node is not None:
                nodes.append(node)
        return nodes

    # statement = [modifier] name "(" args ")" ( ";" | "{" statement* "}" )
    def Statement(self):
        disabled = False
        while self.Peek()[1] in ("%", "#", "!", "*"):
            # '%' (background) and '*' are not part of the rendered solid; '#', '!' are.
            disabled |= self.Take()[1] in ("%", "*")
        kind, name, line = self.Take()
        if kind == "punct" and name == ";":
            return None
        if kind != "id":
            raise CsgError("%d: expected a node name, found %r" % (line, name))
        self.Take("(")
        args = {}
        pos = 0
        while self.Peek()[1] != ")":
            if self.Peek()[0] == "id" and self.toks[self.i + 1][1] == "=":
                key = self.Take()[1]
                self.Take("=")
                args[key] = self.Value()
            else:
                args[pos] = self.Value()
                pos += 1
            if self.Peek()[1] == ",":
                self.Take()
        self.Take(")")
        children = []
        if self.Peek()[1] == "{":
            self.Take()
            while self.Peek()[1] != "}":
                if self.Peek()[0] == "eof":
                    raise CsgError("%d: missing '}' (to close %s at line %d)" %
                                   (self.Peek()[2], name, line))
                child = self.Statement()
                if child is not None:
                    children.append(child)
            self.Take("}")
        else:
            self.Take(";")
        return None if disabled else Node(name, args, children, line)

    # value = number | string | true | false | undef | inf | nan | "[" [value ("," value)*] "]"
    def Value(self):
        kind, text, line = self.Take()
        if kind == "num":
            return float(text)
        if kind == "str":
            return json.loads(text)
        if kind == "id":
            consts = {"true": True, "false": False, "undef": None, "inf": math.inf,
                      "nan": math.nan}
            if text in consts:
                return consts[text]
            raise CsgError("%d: unexpected identifier %r in a value" % (line, text))
        if text == "-" or text == "+":
            raise CsgError("%d: unexpected sign" % line)
        if text == "[":
            items = []
            while self.Peek()[1] != "]":
                items.append(self.Value())
                if self.Peek()[1] == ",":
                    self.Take()
            self.Take("]")
            return items
        raise CsgError("%d: expected a value, found %r" % (line, text))


# ---------------------------------------------------------------------------------------------
# OpenSCAD 2021.01 tessellation rules (facts from its Calc:: and degree trig).

kGridFine = 0.00000095367431640625  # 2^-20: OpenSCAD's GRID_FINE, below it a circle has 3 sides
kSin60 = 0.86602540378443864676


def Reduce360(x):
    if not (0.0 <= x < 360.0):
        x -= 360.0 * math.floor(x / 360.0)
    return x


def SinDeg(x):
    x = Reduce360(x)
    oppose = x >= 180.0
    if oppose:
        x -= 180.0
    if x > 90.0:
        x = 180.0 - x
    if x < 45.0:
        r = 0.5 if x == 30.0 else math.sin(math.radians(x))
    elif x == 45.0:
        r = math.sqrt(0.5)
    elif x == 60.0:
        r = kSin60
    else:
        r = math.cos(math.radians(90.0 - x))
    return -r if oppose else r


def CosDeg(x):
    x = Reduce360(x)
    oppose = x >= 180.0
    if oppose:
        x -= 180.0
    if x > 90.0:
        x = 180.0 - x
        oppose = not oppose
    if x > 45.0:
        r = 0.5 if x == 60.0 else math.sin(math.radians(90.0 - x))
    elif x == 45.0:
        r = math.sqrt(0.5)
    elif x == 30.0:
        r = kSin60
    else:
        r = math.cos(math.radians(x))
    return -r if oppose else r


class Frag:
    """$fn, $fa, $fs of a node (OpenSCAD's defaults 0, 12, 2; $fa/$fs clamped at 0.01)."""

    def __init__(self, args):
        self.fn = float(args.get("$fn", 0) or 0)
        self.fa = max(float(args.get("$fa", 12)), 0.01)
        self.fs = max(float(args.get("$fs", 2)), 0.01)

    def Fragments(self, r):
        if r < kGridFine or math.isinf(self.fn) or math.isnan(self.fn):
            return 3
        if self.fn > 0:
            return int(self.fn) if self.fn >= 3 else 3
        return int(math.ceil(max(min(360.0 / self.fa, r * 2 * math.pi / self.fs), 5)))


def HelixSlices(r_sqr, height, twist, scale, conical, fr):
    twist = abs(twist)
    min_slices = max(math.ceil(twist / 120.0), 1.0)
    r = math.sqrt(r_sqr)
    if r < kGridFine or math.isinf(fr.fn) or math.isnan(fr.fn):
        return min_slices
    if fr.fn > 0:
        return max(math.ceil(twist * fr.fn / 360) if conical else math.ceil(twist / 360.0 * fr.fn),
                   min_slices)
    fa_slices = math.ceil(twist / fr.fa)
    if not conical:
        t = math.radians(twist)
        c = height / t
        length = t * math.sqrt(r_sqr + c * c)
    else:
        rads = math.radians(twist)
        end = rads * scale / (scale - 1) if scale > 1 else rads / (1 - scale)
        start, a = end - rads, r / end

        def Arch(th):
            return 0.5 * a * (th * math.sqrt(1 + th * th) + math.asinh(th))

        spiral = Arch(end) - Arch(start)
        length = math.sqrt(spiral * spiral + height * height)
    return max(min(fa_slices, math.ceil(length / fr.fs)), min_slices)


def DiagonalSlices(delta_sqr, height, fr):
    if math.sqrt(delta_sqr) < kGridFine or math.isinf(fr.fn) or math.isnan(fr.fn):
        return 1
    if fr.fn > 0:
        return max(math.trunc(fr.fn), 1)
    return max(math.ceil(math.sqrt(delta_sqr + height * height) / fr.fs), 1)


# ---------------------------------------------------------------------------------------------
# Mesh files for import() (read before the clock starts).


def ReadOff(path):
    words = []
    with open(path, encoding="utf-8-sig") as f:
        for raw in f:
            raw = raw.split("#", 1)[0].strip()
            if raw:
                words.extend(raw.split())
    head = words.pop(0)
    if not head.endswith("OFF"):
        words.insert(0, head)
    nv, nf = int(words[0]), int(words[1])
    k = 3
    verts = [[float(words[k + 3 * i + j]) for j in range(3)] for i in range(nv)]
    k += 3 * nv
    faces = []
    for _ in range(nf):
        n = int(words[k])
        faces.append([int(w) for w in words[k + 1:k + 1 + n]])
        k += 1 + n
    return verts, faces


def ReadStl(path):
    import struct
    with open(path, "rb") as f:
        data = f.read()
    tris = []
    if data[:5] == b"solid" and b"facet" in data[:1000]:
        nums = re.findall(rb"vertex\s+(\S+)\s+(\S+)\s+(\S+)", data)
        pts = [tuple(float(c) for c in v) for v in nums]
        tris = [pts[i:i + 3] for i in range(0, len(pts) - 2, 3)]
    else:
        n = struct.unpack_from("<I", data, 80)[0]
        for i in range(n):
            vals = struct.unpack_from("<12f", data, 84 + 50 * i)
            tris.append([tuple(vals[3:6]), tuple(vals[6:9]), tuple(vals[9:12])])
    index, verts, faces = {}, [], []
    for t in tris:
        face = []
        for p in t:
            if p not in index:
                index[p] = len(verts)
                verts.append(list(p))
            face.append(index[p])
        faces.append(face)
    return verts, faces


def LoadImports(nodes, base_dirs, cache):
    for node in nodes:
        if node.name == "import":
            name = node.args.get("file") or node.args.get(0)
            if not isinstance(name, str):
                raise Unsupported("import() without a file name (line %d)" % node.line)
            ext = os.path.splitext(name)[1].lower()
            path = next((os.path.join(d, name) for d in base_dirs
                         if os.path.exists(os.path.join(d, name))), None)
            if path is None:
                raise Unsupported("import(): %s not found in %s" % (name, ", ".join(base_dirs)))
            if ext == ".off":
                cache[id(node)] = ReadOff(path)
            elif ext == ".stl":
                cache[id(node)] = ReadStl(path)
            else:
                raise Unsupported("import() of %s files (line %d)" % (ext, node.line))
        LoadImports(node.children, base_dirs, cache)


# ---------------------------------------------------------------------------------------------
# Building (timed): a node → (2, CrossSection) | (3, Manifold) | None (empty).


class Builder:
    def __init__(self, m3d, np, imports):
        self.m, self.np, self.imports = m3d, np, imports

    def Build(self, nodes):
        return self.Union(self.Kids(nodes), "top level")

    def Kids(self, nodes):
        out = []
        for n in nodes:
            r = self.Node(n)
            if r is not None:
                out.append(r)
        return out

    def Dim(self, shapes, where):
        dims = {d for d, _ in shapes}
        if len(dims) > 1:
            raise Unsupported("%s mixes 2D and 3D children" % where)
        return dims.pop() if dims else None

    def Batch(self, shapes, op, where):
        if not shapes:
            return None
        dim = self.Dim(shapes, where)
        if len(shapes) == 1:
            return shapes[0]
        cls = self.m.Manifold if dim == 3 else self.m.CrossSection
        return (dim, cls.batch_boolean([s for _, s in shapes], op))

    def Union(self, shapes, where):
        return self.Batch(shapes, self.m.OpType.Add, where)

    def Node(self, n):
        fn = getattr(self, "N_" + n.name, None)
        if fn is None:
            raise Unsupported("%s() (line %d) has no Manifold equivalent here" % (n.name, n.line))
        return fn(n)

    # Containers.
    def N_group(self, n):
        return self.Union(self.Kids(n.children), "group()")

    N_union = N_group
    N_render = N_group
    N_color = N_group

    def N_difference(self, n):
        kids = [self.Node(c) for c in n.children]
        if not kids or kids[0] is None:
            return None
        rest = [k for k in kids[1:] if k is not None and k[0] == kids[0][0]]
        return self.Batch([kids[0]] + rest, self.m.OpType.Subtract, "difference()")

    def N_intersection(self, n):
        kids = self.Kids(n.children)
        if len(kids) < len(n.children):
            return None  # an empty operand empties the intersection
        return self.Batch(kids, self.m.OpType.Intersect, "intersection()")

    def N_hull(self, n):
        kids = self.Kids(n.children)
        if not kids:
            return None
        dim = self.Dim(kids, "hull()")
        cls = self.m.Manifold if dim == 3 else self.m.CrossSection
        return (dim, cls.batch_hull([s for _, s in kids]))

    def N_minkowski(self, n):
        kids = self.Kids(n.children)
        if not kids:
            return None
        if self.Dim(kids, "minkowski()") == 2:
            raise Unsupported("minkowski() of 2D shapes (line %d): manifold3d has no 2D "
                              "Minkowski sum" % n.line)
        acc = kids[0][1]
        for _, s in kids[1:]:
            acc = acc.minkowski_sum(s)
        return (3, acc)

    def N_multmatrix(self, n):
        kid = self.Union(self.Kids(n.children), "multmatrix()")
        if kid is None:
            return None
        m = n.args.get("m", n.args.get(0))
        if kid[0] == 3:
            return (3, kid[1].transform(self.np.array([row[:4] for row in m[:3]], dtype=float)))
        t = self.np.array([[m[0][0], m[0][1], m[0][3]], [m[1][0], m[1][1], m[1][3]]], dtype=float)
        if t[0, 0] * t[1, 1] - t[0, 1] * t[1, 0] == 0:
            return None  # OpenSCAD: a singular 2D transform gives nothing
        return (2, kid[1].transform(t))

    def N_resize(self, n):
        kid = self.Union(self.Kids(n.children), "resize()")
        if kid is None:
            return None
        new = list(n.args.get("newsize", [0, 0, 0])) + [0, 0, 0]
        auto = list(n.args.get("auto", [0, 0, 0])) + [0, 0, 0]
        dims = kid[0]
        if dims == 3:
            bb = kid[1].bounding_box()
            size = [bb[3] - bb[0], bb[4] - bb[1], bb[5] - bb[2]]
        else:
            bb = kid[1].bounds()
            size = [bb[2] - bb[0], bb[3] - bb[1]]
        scale = [new[i] / size[i] if new[i] > 0 and size[i] > 0 else None for i in range(dims)]
        known = [s for s in scale if s is not None]
        big = max(known) if known else 1.0
        scale = [s if s is not None else (big if auto[i] else 1.0) for i, s in enumerate(scale)]
        return (dims, kid[1].scale(scale))

    # 3D primitives.
    def N_cube(self, n):
        size = n.args.get("size", [1, 1, 1])
        if not isinstance(size, list):
            size = [size] * 3
        if min(size) <= 0:
            return None
        return (3, self.m.Manifold.cube(size, bool(n.args.get("center", False))))

    def N_sphere(self, n):
        np = self.np
        r = float(n.args.get("r", 1))
        if r <= 0:
            return None
        k = Frag(n.args).Fragments(r)
        rings = (k + 1) // 2
        ca = np.array([CosDeg(360.0 * i / k) for i in range(k)])
        sa = np.array([SinDeg(360.0 * i / k) for i in range(k)])
        verts = np.empty((rings * k, 3))
        for i in range(rings):
            phi = 180.0 * (i + 0.5) / rings
            rr, z = r * SinDeg(phi), r * CosDeg(phi)
            verts[i * k:(i + 1) * k, 0] = rr * ca
            verts[i * k:(i + 1) * k, 1] = rr * sa
            verts[i * k:(i + 1) * k, 2] = z
        # Ring 0 is the top (z > 0): its n-gon counter-clockwise from above, fanned; then the
        # bands as two triangles per quad; the bottom ring's n-gon reversed.
        j = np.arange(k)
        jn = (j + 1) % k
        top = np.stack([np.zeros(k - 2, dtype=int), np.arange(1, k - 1), np.arange(2, k)], 1)
        bands = []
        for i in range(rings - 1):
            a, b = i * k, (i + 1) * k
            bands.append(np.stack([b + j, b + jn, a + j], 1))
            bands.append(np.stack([b + jn, a + jn, a + j], 1))
        last = (rings - 1) * k
        bot = np.stack([np.full(k - 2, last), last + np.arange(2, k), last + np.arange(1, k - 1)], 1)
        tris = np.concatenate([top] + bands + [bot]).astype(np.uint64)
        return (3, self.m.Manifold(self.m.Mesh64(vert_properties=verts, tri_verts=tris)))

    def N_cylinder(self, n):
        h = float(n.args.get("h", 1))
        r1 = float(n.args.get("r1", n.args.get("r", 1)))
        r2 = float(n.args.get("r2", n.args.get("r", 1)))
        if h <= 0 or r1 < 0 or r2 < 0 or (r1 == 0 and r2 == 0):
            return None
        k = Frag(n.args).Fragments(max(r1, r2))
        center = bool(n.args.get("center", False))
        if r1 == 0:  # Manifold wants the base radius positive: build the cone upside down
            c = self.m.Manifold.cylinder(h, r2, 0.0, k, center).mirror([0, 0, 1])
            return (3, c if center else c.translate([0, 0, h]))
        return (3, self.m.Manifold.cylinder(h, r1, r2, k, center))

    def N_polyhedron(self, n):
        np = self.np
        pts = np.asarray(n.args.get("points", []), dtype=float)
        faces = n.args.get("faces", n.args.get("triangles"))
        if faces is None or len(pts) == 0:
            return None
        tris = []
        for face in faces:
            face = [int(i) for i in face][::-1]  # OpenSCAD's faces are clockwise from outside
            if len(face) == 3:
                tris.append(face)
            elif len(face) > 3:
                tris.extend(self.TriangulateFace(pts, face))
        mesh = self.m.Mesh64(vert_properties=pts, tri_verts=np.asarray(tris, dtype=np.uint64))
        return (3, self.m.Manifold(mesh))

    def TriangulateFace(self, pts, face):
        np = self.np
        p = pts[face]
        normal = np.zeros(3)  # Newell's normal
        for i in range(len(p)):
            a, b = p[i], p[(i + 1) % len(p)]
            normal += [(a[1] - b[1]) * (a[2] + b[2]), (a[2] - b[2]) * (a[0] + b[0]),
                       (a[0] - b[0]) * (a[1] + b[1])]
        axis = int(np.argmax(np.abs(normal)))
        u, v = [(1, 2), (2, 0), (0, 1)][axis]
        flat = p[:, [u, v]] if normal[axis] > 0 else p[:, [v, u]]
        local = self.m.triangulate([np.ascontiguousarray(flat)])
        return [[face[i] for i in t] for t in np.asarray(local)]

    def N_import(self, n):
        np = self.np
        verts, faces = self.imports[id(n)]
        tris = []
        for f in faces:
            tris.extend([f[0], f[i], f[i + 1]] for i in range(1, len(f) - 1))
        mesh = self.m.Mesh64(vert_properties=np.asarray(verts, dtype=float),
                             tri_verts=np.asarray(tris, dtype=np.uint64))
        mesh.merge()
        return (3, self.m.Manifold(mesh))

    # 2D primitives and operations.
    def N_square(self, n):
        size = n.args.get("size", [1, 1])
        if not isinstance(size, list):
            size = [size, size]
        if min(size) <= 0:
            return None
        return (2, self.m.CrossSection.square(size, bool(n.args.get("center", False))))

    def N_circle(self, n):
        r = float(n.args.get("r", 1))
        if r <= 0:
            return None
        return (2, self.m.CrossSection.circle(r, Frag(n.args).Fragments(r)))

    def N_polygon(self, n):
        np = self.np
        pts = n.args.get("points", [])
        paths = n.args.get("paths")
        if paths is None:
            paths = [list(range(len(pts)))]
        contours = [np.asarray([pts[int(i)] for i in path], dtype=float) for path in paths
                    if len(path) >= 3]
        if not contours:
            return None
        if hasattr(self.m, "FillRule"):  # manifold3d 3.x
            return (2, self.m.CrossSection(contours, self.m.FillRule.EvenOdd))
        return (2, self.m.CrossSection.even_odd(contours))  # 4.x

    def N_offset(self, n):
        kid = self.Union(self.Kids(n.children), "offset()")
        if kid is None:
            return None
        if kid[0] != 2:
            raise Unsupported("offset() of a 3D child (line %d)" % n.line)
        jt = self.m.JoinType
        if "delta" in n.args:
            amount = float(n.args["delta"])
            join = jt.Square if n.args.get("chamfer") else jt.Miter
            return (2, kid[1].offset(amount, join, 1000000.0))  # OpenSCAD's miter limit
        amount = float(n.args.get("r", 1))
        k = Frag(n.args).Fragments(abs(amount))
        return (2, kid[1].offset(amount, jt.Round, 2.0, k))

    def N_projection(self, n):
        kid = self.Union(self.Kids(n.children), "projection()")
        if kid is None:
            return None
        if n.args.get("cut"):
            return (2, kid[1].slice(0.0))
        return (2, kid[1].project())

    # Extrusions.
    def Shape2d(self, n, what):
        kid = self.Union(self.Kids(n.children), what)
        if kid is not None and kid[0] != 2:
            raise Unsupported("%s of a 3D child (line %d)" % (what, n.line))
        return None if kid is None or kid[1].is_empty() else kid[1]

    def N_linear_extrude(self, n):
        cs = self.Shape2d(n, "linear_extrude()")
        h = float(n.args.get("height", 100))
        if cs is None or h <= 0:
            return None
        scale = n.args.get("scale", [1, 1])
        if not isinstance(scale, list):
            scale = [scale, scale]
        sx, sy = max(float(scale[0]), 0.0), max(float(scale[1]), 0.0)
        twist = float(n.args.get("twist", 0) or 0)
        fr = Frag(n.args)
        slices = n.args.get("slices")
        if slices is not None and int(slices) > 0:
            slices = int(slices)
        else:
            pts = [p for poly in cs.to_polygons() for p in poly]
            if twist != 0:
                r_sqr = max(float(p[0] * p[0] + p[1] * p[1]) for p in pts)
                conical = not ((sx == 1.0 and sy == 1.0) or sx != sy)
                slices = HelixSlices(r_sqr, h, twist, sx, conical, fr)
            elif sx != sy:
                d_sqr = max(float((p[0] - p[0] * sx) ** 2 + (p[1] - p[1] * sy) ** 2) for p in pts)
                slices = DiagonalSlices(d_sqr, h, fr)
            else:
                slices = 1
        if twist == 0 and sx == sy:
            # Planar walls: Manifold's own extrusion is the same solid with the same triangles.
            solid = self.m.Manifold.extrude(cs, h, int(slices) - 1, 0.0, (sx, sy))
        elif sx == 0 or sy == 0:
            raise Unsupported("linear_extrude() with a zero scale and twist or unequal scales "
                              "(line %d): OpenSCAD's degenerate top is not rebuilt here" % n.line)
        else:
            # Twisted or unequally scaled walls are not planar: which diagonal splits each quad
            # changes the solid (4 % of the volume on samples/twisted_tower), and Manifold's
            # extrude always takes the same one, so the walls are built with OpenSCAD's rule.
            solid = self.TwistedExtrude(cs, h, int(slices), twist, sx, sy)
        if n.args.get("center"):
            solid = solid.translate([0, 0, -h / 2])
        return (3, solid)

    def TwistedExtrude(self, cs, h, slices, twist, sx, sy):
        """OpenSCAD 2021.01's linear_extrude walls: level j is the shape scaled by
        1 − (1 − s)·j/slices after a turn by −twist·j/slices; each wall quad is split along its
        shorter diagonal (lengths equal within 10 ppm: by the outline's orientation)."""
        np = self.np
        polys = [np.asarray(p, dtype=float) for p in cs.to_polygons() if len(p) >= 3]
        flat = np.concatenate(polys)
        total = len(flat)
        levels = []
        for j in range(slices + 1):
            rot = twist * j / slices
            c, s = CosDeg(-rot), SinDeg(-rot)
            ax, ay = 1 - (1 - sx) * j / slices, 1 - (1 - sy) * j / slices
            x = ax * c * flat[:, 0] + ax * -s * flat[:, 1]
            y = ay * s * flat[:, 0] + ay * c * flat[:, 1]
            levels.append(np.stack([x, y, np.full(total, h * j / slices)], 1))
        verts = np.concatenate(levels)
        cap = np.asarray(self.m.triangulate(polys), dtype=np.int64).reshape(-1, 3)
        tris = [cap[:, ::-1], cap + slices * total]  # bottom faces down, top up
        back_twist = twist * 1 / slices <= 0
        start = 0
        for poly in polys:
            k = len(poly)
            x, y = poly[:, 0], poly[:, 1]
            positive = float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y)) > 0
            flip = (not positive) != back_twist
            prev = start + np.arange(k)
            curr = start + (np.arange(k) + 1) % k
            for j in range(slices):
                lo, hi = j * total, (j + 1) * total
                p1, c1, p2, c2 = prev + lo, curr + lo, prev + hi, curr + hi
                d1 = np.sqrt(((verts[p1, :2] - verts[c2, :2]) ** 2).sum(1))
                d2 = np.sqrt(((verts[c1, :2] - verts[p2, :2]) ** 2).sum(1))
                # sgn_vdiff: equal when 2·|l1 − l2|·1e5 <= l1 + l2.
                sign = np.where(2 * np.abs(d1 - d2) * 1e5 > d1 + d2, np.where(d1 < d2, -1, 1), 0)
                split_first = (sign == -1) | ((sign == 0) & (not flip))
                a = np.where(split_first[:, None], np.stack([p1, c1, c2], 1),
                             np.stack([p1, c1, p2], 1))
                b = np.where(split_first[:, None], np.stack([p1, c2, p2], 1),
                             np.stack([c1, c2, p2], 1))
                tris += [a, b]
            start += k
        mesh = self.m.Mesh64(vert_properties=verts,
                             tri_verts=np.concatenate(tris).astype(np.uint64))
        return self.m.Manifold(mesh)

    def N_rotate_extrude(self, n):
        cs = self.Shape2d(n, "rotate_extrude()")
        if cs is None:
            return None
        angle = float(n.args.get("angle", 360))
        if not math.isfinite(angle) or angle <= -360 or angle > 360:
            angle = 360.0
        if angle == 0:
            return None
        b = cs.bounds()
        min_x, max_x = min(b[0], 0.0), max(b[2], 0.0)
        if min_x < 0 and max_x > 0:
            raise Unsupported("rotate_extrude() of a shape on both sides of the axis "
                              "(OpenSCAD: error)")
        segments = max(int(Frag(n.args).Fragments(max_x - min_x) * abs(angle) / 360), 1)
        if min_x < 0:  # a shape left of the axis sweeps the mirror image, turned by 180°
            cs = cs.mirror([1, 0])
        if angle == 360:
            solid = self.m.Manifold.revolve(cs, max(segments, 3), 360.0)
            # OpenSCAD's rings sit at 180° − j·360°/n, Manifold's at j·360°/n.
            turn = 0.0 if min_x < 0 else 180.0
        else:
            # manifold3d 3.5.5 makes exactly circular_segments segments over a partial angle,
            # but no fewer than 3.
            if segments < 3:
                raise Unsupported("rotate_extrude(angle=%g) with %d segment(s) (line %d): "
                                  "Manifold's revolve makes at least 3" % (angle, segments, n.line))
            solid = self.m.Manifold.revolve(cs, segments, abs(angle))
            if angle < 0:
                solid = solid.mirror([0, 1, 0])
            turn = 180.0 if min_x < 0 else 0.0
        if turn:
            solid = solid.rotate([0, 0, turn])
        return (3, solid)


# ---------------------------------------------------------------------------------------------


def Median(xs):
    s = sorted(xs)
    return s[(len(s) - 1) // 2] if len(s) % 2 else 0.5 * (s[len(s) // 2 - 1] + s[len(s) // 2])


def WriteOff(path, mesh, np):
    v = np.asarray(mesh.vert_properties)[:, :3]
    t = np.asarray(mesh.tri_verts)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(v), len(t)))
        for p in v:
            f.write("%r %r %r\n" % (float(p[0]), float(p[1]), float(p[2])))
        for tri in t:
            f.write("3 %d %d %d\n" % (tri[0], tri[1], tri[2]))
    os.replace(tmp, path)


def Main(argv):
    import argparse
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csg")
    ap.add_argument("-o", dest="out")
    ap.add_argument("--reps", type=int, default=1)
    ap.add_argument("--compare", metavar="REF.off",
                    help="after timing: volume and symmetric difference against this mesh")
    ap.add_argument("--base-dir", action="append", default=[],
                    help="where import() files are looked up (after the .csg's folder)")
    ap.add_argument("--threads", type=int, default=1,
                    help="CPUs this process may use (oneTBB follows the affinity mask); 0: all")
    a = ap.parse_args(argv)

    threads = len(os.sched_getaffinity(0))
    if a.threads > 0 and threads > a.threads:
        cpus = sorted(os.sched_getaffinity(0))[:a.threads]
        os.sched_setaffinity(0, cpus)  # before oneTBB starts its pool
        threads = a.threads
    import numpy as np
    import manifold3d as m3d
    from importlib.metadata import version

    def Emit(obj):
        obj.update({"manifold3d": version("manifold3d"), "threads": threads})
        print(json.dumps(obj))

    try:
        with open(a.csg, encoding="utf-8") as f:
            tree = Parser(f.read()).File()
    except (OSError, CsgError) as e:
        print("manifold_csg.py: %s: error: %s" % (a.csg, e), file=sys.stderr)
        return 1
    try:
        imports = {}
        LoadImports(tree, [os.path.dirname(os.path.abspath(a.csg))] + a.base_dir, imports)
        cpu_runs, wall_runs = [], []
        for _ in range(max(a.reps, 1)):
            builder = Builder(m3d, np, imports)
            c0, w0 = time.process_time(), time.perf_counter()
            result = builder.Build(tree)
            if result is not None and result[0] == 3:
                mesh = result[1].to_mesh64()
            c1, w1 = time.process_time(), time.perf_counter()
            cpu_runs.append(c1 - c0)
            wall_runs.append(w1 - w0)
    except Unsupported as e:
        Emit({"status": "n/a", "reason": str(e)})
        return 0
    if result is None:
        Emit({"status": "n/a", "reason": "the model is empty"})
        return 0
    if result[0] == 2:
        Emit({"status": "n/a", "reason": "the model is 2D (no mesh to compare)"})
        return 0
    solid = result[1]
    if solid.status() != m3d.Error.NoError:
        Emit({"status": "n/a", "reason": "Manifold error %s" % solid.status().name})
        return 0
    if a.out:
        WriteOff(a.out, mesh, np)
    report = {"status": "ok", "cpu": Median(cpu_runs), "wall": Median(wall_runs),
              "cpu_runs": cpu_runs, "wall_runs": wall_runs, "triangles": solid.num_tri(),
              "vertices": solid.num_vert(), "volume": solid.volume()}
    if a.compare:
        report.update(Compare(solid, a.compare, m3d, np))
    Emit(report)
    return 0


def Compare(solid, path, m3d, np):
    """Volume of the reference mesh (divergence theorem on its faces, so no boolean can bend
    it), the relative volume difference, and, when the reference loads as a manifold, the
    volumes of solid − ref and ref − solid by Manifold's booleans."""
    verts, faces = ReadOff(path)
    v = np.asarray(verts, dtype=float)
    tris = np.asarray([[f[0], f[i], f[i + 1]] for f in faces for i in range(1, len(f) - 1)],
                      dtype=np.int64).reshape(-1, 3)
    ref_volume = float(np.einsum("ij,ij->i", v[tris[:, 0]],
                                 np.cross(v[tris[:, 1]], v[tris[:, 2]])).sum() / 6)
    out = {"ref_volume": ref_volume,
           "rel_volume_diff": (solid.volume() - ref_volume) / ref_volume if ref_volume else None}
    mesh = m3d.Mesh64(vert_properties=v, tri_verts=tris.astype(np.uint64))
    mesh.merge()
    ref = m3d.Manifold(mesh)
    if ref.status() == m3d.Error.NoError and not ref.is_empty():
        out["solid_minus_ref"] = (solid - ref).volume()
        out["ref_minus_solid"] = (ref - solid).volume()
        out["rel_sym_diff"] = (out["solid_minus_ref"] + out["ref_minus_solid"]) / ref_volume
    else:
        out["ref_status"] = ref.status().name
    return out


if __name__ == "__main__":
    sys.exit(Main(sys.argv[1:]))
