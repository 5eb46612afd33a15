#!/usr/bin/env python3
"""bench/peers/peers.py — the peers comparison: the same input meshes through bspcsg, OpenSCAD
(Debian 2021.01, CGAL Nef polyhedra), Manifold (PyPI manifold3d), csg.js (npm csg) and JSCAD
(npm @jscad/modeling); wall time per run, output triangles, one closed/manifold check for all.

Run through run.sh, which prepares the cache (venv, npm packages). Usage:
  peers.py --cache DIR --bspcsg BIN [--meshes DIR] [--timeout S] [--tools a,b] [--cases a,b]
Prints a Markdown table on stdout.

Inputs are written once as OFF files (shortest round-trip decimals), so every tool reads the
same coordinates: cube minus a 64-segment sphere, the union of 20 overlapping 48-segment spheres,
20 horizontal slabs ∩ 20 vertical slabs (apart, and with coplanar faces), and the real-mesh pairs
of the paper tables (each mesh normalised to the unit box).
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


# ----------------------------------------------------------------------------- meshes
def read_mesh(path):
    """OBJ or OFF (OFF may have a BOM, no edge count, quads) -> (vertices, faces)."""
    verts, faces = [], []
    with open(path, encoding="utf-8-sig", errors="replace") as f:
        text = f.read()
    if path.lower().endswith(".obj"):
        for line in text.splitlines():
            p = line.split()
            if not p:
                continue
            if p[0] == "v":
                verts.append(tuple(float(x) for x in p[1:4]))
            elif p[0] == "f":
                idx = []
                for tok in p[1:]:
                    i = int(tok.split("/")[0])
                    idx.append(i - 1 if i > 0 else len(verts) + i)
                faces.append(idx)
        return verts, faces
    tokens = []
    for line in text.splitlines():
        line = line.split("#")[0].strip()
        if line:
            tokens.extend(line.split())
    if tokens[0].upper().endswith("OFF"):
        if tokens[0].upper() != "OFF":
            raise ValueError("unsupported OFF variant " + tokens[0])
        tokens = tokens[1:]
    nv, nf = int(tokens[0]), int(tokens[1])
    pos = 2
    # Header with or without the edge count: the count is present when the token after it
    # cannot start the vertex list consistently; OFF writers almost always include it.
    rest = len(tokens) - pos
    if rest != 3 * nv + sum_face_tokens(tokens, pos + 3 * nv, nf):
        pos = 3
    for _ in range(nv):
        verts.append(tuple(float(x) for x in tokens[pos:pos + 3]))
        pos += 3
    for _ in range(nf):
        n = int(tokens[pos])
        faces.append([int(x) for x in tokens[pos + 1:pos + 1 + n]])
        pos += 1 + n
    return verts, faces


def sum_face_tokens(tokens, pos, nf):
    total = 0
    try:
        for _ in range(nf):
            n = int(tokens[pos + total])
            total += 1 + n
    except (ValueError, IndexError):
        return -1
    return total


def write_off(path, verts, faces):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(verts), len(faces)))
        for v in verts:
            f.write("%r %r %r\n" % (float(v[0]), float(v[1]), float(v[2])))
        for face in faces:
            f.write("%d %s\n" % (len(face), " ".join(str(i) for i in face)))


def normalise(verts, center=(0, 0, 0), size=1.0):
    lo = [min(v[k] for v in verts) for k in range(3)]
    hi = [max(v[k] for v in verts) for k in range(3)]
    ext = max(hi[k] - lo[k] for k in range(3))
    s = size / ext
    return [tuple(center[k] + (v[k] - 0.5 * (lo[k] + hi[k])) * s for k in range(3)) for v in verts]


def moved(verts, t, s=1.0):
    return [tuple(v[k] * s + t[k] for k in range(3)) for v in verts]


def box(lo, hi):
    v = [((hi[0] if i & 1 else lo[0]), (hi[1] if i & 2 else lo[1]), (hi[2] if i & 4 else lo[2]))
         for i in range(8)]
    f = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]
    return v, f


def sphere(c, r, segments):
    """OpenSCAD's sphere tessellation: rings at polar angles (i + 0.5) / rings * 180 deg,
    rings = (segments + 1) // 2, each ring a segments-gon; poles capped by the end rings."""
    rings = (segments + 1) // 2
    verts, faces = [], []
    for i in range(rings):
        phi = math.pi * (i + 0.5) / rings
        rr, z = r * math.sin(phi), r * math.cos(phi)
        for j in range(segments):
            t = 2 * math.pi * j / segments
            verts.append((c[0] + rr * math.cos(t), c[1] + rr * math.sin(t), c[2] + z))
    faces.append(list(range(segments)))  # top cap (z > 0), counter-clockwise from +z
    for i in range(rings - 1):
        a, b = i * segments, (i + 1) * segments
        for j in range(segments):
            k = (j + 1) % segments
            faces.append([a + j, b + j, b + k, a + k])
    last = (rings - 1) * segments
    faces.append([last + j for j in range(segments)][::-1])  # bottom cap, CCW from -z
    return verts, faces


def orient_outward(verts, faces):
    """Flip every face if the signed volume is negative (keeps the generators honest)."""
    vol = 0.0
    for f in faces:
        for i in range(1, len(f) - 1):
            a, b, c = verts[f[0]], verts[f[i]], verts[f[i + 1]]
            vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                    a[2] * (b[0] * c[1] - b[1] * c[0]))
    return faces if vol > 0 else [f[::-1] for f in faces]


def triangulate(faces):
    return [[f[0], f[i], f[i + 1]] for f in faces for i in range(1, len(f) - 1)]


# ----------------------------------------------------------------------------- cases
def make_cases(work, mesh_dir):
    """Writes the input OFF files; returns [(name, op, [files], OpenSCAD script or None)]. The
    script builds the same solids with OpenSCAD's own primitives (the OFF spheres use OpenSCAD's
    sphere tessellation), for `openscad x.scad` and `bspcsg x.scad` (tools *-scad)."""
    cases = []

    def put(name, v, f):
        path = os.path.join(work, name + ".off")
        write_off(path, v, triangulate(orient_outward(v, f)))
        return path

    cube = put("cube", *box((-1, -1, -1), (1, 1, 1)))
    ball = put("ball64", *sphere((0, 0, 0), 1.3, 64))
    cases.append(("cube − sphere (64 seg)", "difference", [cube, ball],
                  "difference() { cube(2, center = true); sphere(r = 1.3, $fn = 64); }\n"))
    spheres = []
    for i in range(20):
        a = 2 * math.pi * i / 20
        spheres.append(put("s48_%02d" % i, *sphere((math.cos(a), math.sin(a), 0.15 * math.sin(3 * a)),
                                                   0.45, 48)))
    cases.append(("union of 20 spheres (48 seg)", "union", spheres,
                  "for (i = [0:19]) let(a = 360 * i / 20)\n"
                  "  translate([cos(a), sin(a), 0.15 * sin(3 * a)]) sphere(r = 0.45, $fn = 48);\n"))
    for coplanar in (False, True):
        n = 20
        hs, vs = [], []
        for i in range(n):
            z = -1 + 2.0 * (i + 0.25) / n
            x = -1 + 2.0 * (i + 0.25) / n
            hs.append(box((-1, -1, z), (1, 1, z + 1.0 / n)))
            if coplanar:  # same y faces and the same outer x faces as the horizontal slabs
                vs.append(box((x, -1, -1), (x + 1.0 / n, 1, 1)))
            else:
                vs.append(box((x + 0.01, -0.9, -1.1), (x + 0.01 + 1.0 / n, 0.9, 1.1)))
        tag = "cop" if coplanar else "sep"
        h = put("h20_" + tag, *merge_meshes(hs))
        v = put("v20_" + tag, *merge_meshes(vs))
        if coplanar:
            vscad = "translate([-1 + 2 * (i + 0.25) / 20, -1, -1]) cube([1 / 20, 2, 2]);"
        else:
            vscad = "translate([-1 + 2 * (i + 0.25) / 20 + 0.01, -0.9, -1.1]) cube([1 / 20, 1.8, 2.2]);"
        scad = ("intersection() {\n"
                "  union() for (i = [0:19]) translate([-1, -1, -1 + 2 * (i + 0.25) / 20]) cube([2, 2, 1 / 20]);\n"
                "  union() for (i = [0:19]) %s\n}\n" % vscad)
        cases.append(("20 horizontal ∩ 20 vertical slabs" + (" (coplanar faces)" if coplanar else ""),
                      "intersection", [h, v], scad))
    if mesh_dir and os.path.isdir(mesh_dir):
        def real(name, file, t=(0, 0, 0), s=1.0, rotz=0.0):
            v, f = read_mesh(os.path.join(mesh_dir, file))
            used = sorted({i for face in f for i in face})
            remap = {old: new for new, old in enumerate(used)}
            v = [v[i] for i in used]
            f = [[remap[i] for i in face] for face in f]
            v = normalise(v)
            if rotz:
                c, sn = math.cos(math.radians(rotz)), math.sin(math.radians(rotz))
                v = [(c * x - sn * y, sn * x + c * y, z) for x, y, z in v]
            return put(name, moved(v, t, s), f)
        bunny = real("bunny", "bunny_closed_26k.obj")
        knot = real("knot", "knot.off", (0.05, 0.05, 0.0), 0.9)
        cases.append(("Bunny ∩ Knot", "intersection", [bunny, knot], None))
        spot = real("spot", "spot.obj")
        goblet = real("goblet", "goblet.off", (0.1, 0, 0.1), 0.9)
        cases.append(("Beethoven (spot) ∩ Goblet", "intersection", [spot, goblet], None))
        sph = real("sphere_b", "sphere.obj", (0.15, 0.1, 0.2), 0.9)
        cases.append(("Beethoven (spot) ∩ Sphere", "intersection", [spot, sph], None))
        pig = real("pig", "pig.off")
        mush = put("mushroom", *moved_mesh(mushroom(), (0.1, 0.05, 0.35), 0.6))
        cases.append(("Pig ∪ Mushroom", "union", [pig, mush], None))
        # Issue 2's real-mesh pairs (the second operand shifted, scaled or turned about z).
        bunny2 = real("bunny_shifted", "bunny_closed_26k.obj", (0.3, 0.1, 0.0))
        cases.append(("Bunny ∪ shifted Bunny", "union", [bunny, bunny2], None))
        sph6 = real("sphere_06", "sphere.obj", (0.2, 0.1, 0.0), 0.6)
        cases.append(("Knot − scaled Sphere", "difference", [knot, sph6], None))
        arma = real("armadillo346k", "armadillo_loop1_346k.obj")
        sph5 = real("sphere_05", "sphere.obj", (0.1, 0.2, 0.05), 0.5)
        cases.append(("Armadillo (346k) − Sphere", "difference", [arma, sph5], None))
        fan = real("fandisk", "fandisk.obj")
        fan2 = real("fandisk_rot", "fandisk.obj", (0.05, 0.0, 0.02), 1.0, 30.0)
        cases.append(("Fandisk ∪ rotated Fandisk", "union", [fan, fan2], None))
    return cases


def merge_meshes(meshes):
    verts, faces = [], []
    for v, f in meshes:
        base = len(verts)
        verts.extend(v)
        faces.extend([[base + i for i in face] for face in f])
    return verts, faces


def mushroom(segments=36):
    """A sphere cap on a cylinder (as bench_core.cpp's MushroomMesh), normalised to the unit box."""
    h = 1.0
    stem, cap, cap_base = 0.16 * h, 0.5 * h, 0.55 * h
    prof = [(stem, 0), (stem, cap_base), (cap, cap_base)]
    for i in range(1, 26):
        t = 0.5 * math.pi * i / 26
        prof.append((cap * math.cos(t), cap_base + (h - cap_base) * math.sin(t)))
    verts = [(0, 0, 0)]
    for r, z in prof:
        for j in range(segments):
            t = 2 * math.pi * j / segments
            verts.append((r * math.cos(t), r * math.sin(t), z))
    top = len(verts)
    verts.append((0, 0, h))
    at = lambda ring, j: 1 + ring * segments + j % segments
    faces = []
    for j in range(segments):
        faces.append([0, at(0, j + 1), at(0, j)])
        for k in range(len(prof) - 1):
            faces.append([at(k, j), at(k, j + 1), at(k + 1, j + 1), at(k + 1, j)])
        faces.append([top, at(len(prof) - 1, j), at(len(prof) - 1, j + 1)])
    return normalise(verts), faces


def moved_mesh(mesh, t, s):
    return moved(mesh[0], t, s), mesh[1]


# ----------------------------------------------------------------------------- the checker
def check(path):
    """Output mesh -> (triangles, closed, manifold, volume). Corners welded where coordinates are
    exactly equal; polygons fan-triangulated. closed: every undirected edge in exactly two
    triangles; manifold: closed, each directed edge used once (consistent orientation), no
    degenerate triangle, and no vertex whose triangle fan splits into several cycles."""
    import numpy as np
    verts, faces = read_any(path)
    if not faces:
        return 0, False, False, 0.0
    v = np.asarray(verts, dtype=np.float64)
    _, inverse = np.unique(v, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    tris = np.asarray(triangulate(faces), dtype=np.int64)
    t = inverse[tris]
    degenerate = int(np.sum((t[:, 0] == t[:, 1]) | (t[:, 1] == t[:, 2]) | (t[:, 0] == t[:, 2])))
    directed = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    und = np.sort(directed, axis=1)
    _, und_counts = np.unique(und, axis=0, return_counts=True)
    closed = bool(np.all(und_counts == 2))
    _, dir_counts = np.unique(directed, axis=0, return_counts=True)
    oriented = bool(np.all(dir_counts == 1))
    manifold = closed and oriented and degenerate == 0 and vertex_manifold(t)
    a, b, c = v[tris[:, 0]], v[tris[:, 1]], v[tris[:, 2]]
    volume = float(np.sum(np.einsum("ij,ij->i", a, np.cross(b, c))) / 6.0)
    return len(tris), closed, manifold, volume


def vertex_manifold(t):
    """Each vertex's incident triangles form one fan (no pinched vertices)."""
    nxt = {}
    for tri in t.tolist():
        for i in range(3):
            a, b, c = tri[i], tri[(i + 1) % 3], tri[(i + 2) % 3]
            nxt.setdefault(a, {})[b] = c  # around vertex a: edge a->b continues to a->c
    for a, ring in nxt.items():
        start = next(iter(ring))
        cur, steps = start, 0
        while True:
            cur = ring.get(cur)
            steps += 1
            if cur is None or cur == start or steps > len(ring):
                break
        if steps != len(ring):
            return False
    return True


def read_any(path):
    if path.lower().endswith(".stl"):
        return read_stl(path)
    return read_mesh(path)


def read_stl(path):
    import struct
    with open(path, "rb") as f:
        data = f.read()
    verts, faces = [], []
    if data[:5] == b"solid" and b"facet" in data[:512]:
        for line in data.decode(errors="replace").splitlines():
            p = line.split()
            if p and p[0] == "vertex":
                verts.append(tuple(float(x) for x in p[1:4]))
        faces = [[i, i + 1, i + 2] for i in range(0, len(verts), 3)]
        return verts, faces
    n = struct.unpack_from("<I", data, 80)[0]
    for k in range(n):
        vals = struct.unpack_from("<12f", data, 84 + 50 * k)
        for j in range(3):
            verts.append(tuple(vals[3 + 3 * j:6 + 3 * j]))
        faces.append([3 * k, 3 * k + 1, 3 * k + 2])
    return verts, faces


# ----------------------------------------------------------------------------- the tools
def run_tool(tool, op, inputs, out, a, scad=None):
    """Returns (process seconds, compute seconds or None, error or None). Process: CPU time of
    one process that starts, reads the inputs, computes and writes the output. Compute: for the
    libraries (Manifold, csg.js, JSCAD) their own CPU time from parsed arrays to the output mesh
    (no interpreter start-up, no file parsing); for the CLIs the process time again."""
    if tool == "bspcsg":
        # No --stats: it builds and merges the whole trees after the output, for their sizes.
        cmd = [a.bspcsg, "boolean", op] + inputs + ["-o", out]
    elif tool == "openscad":
        scad = out[:-4] + ".scad"
        # Absolute paths: OpenSCAD resolves import() against the script's folder.
        body = "".join('import("%s");\n' % os.path.abspath(p) for p in inputs)
        word = {"union": "union", "intersection": "intersection", "difference": "difference"}[op]
        with open(scad, "w") as f:
            f.write("%s() {\n%s}\n" % (word, body))
        cmd = ["openscad", "-o", out, scad]
    elif tool in ("bspcsg-scad", "openscad-scad"):
        script = out[:-4] + ".scad"
        with open(script, "w") as f:
            f.write(scad)
        cmd = ([a.bspcsg, script, "-o", out] if tool == "bspcsg-scad"
               else ["openscad", "-o", out, script])
    elif tool == "manifold":
        cmd = [os.path.join(a.cache, "venv", "bin", "python"), os.path.join(HERE, "run_manifold.py"),
               op, out] + inputs
    elif tool in ("csgjs", "jscad"):
        cmd = ["node", os.path.join(HERE, "run_js.mjs"), tool, op, out] + inputs
    else:
        return 0, "unknown tool"
    env = dict(os.environ, NODE_PATH=os.path.join(a.cache, "npm", "node_modules"))
    # CPU seconds (user + sys) of the tool's process, from wait4: on a shared machine the wall
    # time mostly measures the other jobs. The timeout is on wall time.
    errf = open(out + ".stderr", "w+")
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=errf, env=env)
    t0 = time.monotonic()
    while True:
        pid, status, ru = os.wait4(p.pid, os.WNOHANG)
        if pid:
            break
        if time.monotonic() - t0 > a.timeout:
            p.kill()
            os.wait4(p.pid, 0)
            return a.timeout, None, "timeout (%.0f s wall)" % a.timeout
        time.sleep(0.01)
    dt = ru.ru_utime + ru.ru_stime
    errf.seek(0)
    stderr = errf.read()
    errf.close()
    code = os.waitstatus_to_exitcode(status)
    if code != 0 or not os.path.exists(out):
        msg = (stderr.strip().splitlines() or ["exit %d" % code])[-1]
        return dt, None, "failed: " + msg[:120]
    compute = dt  # CLIs (bspcsg, OpenSCAD): the whole process, start-up and file I/O included
    for line in stderr.splitlines():
        if line.startswith("PEER_COMPUTE "):  # libraries: their own CPU time, parsed arrays in
            compute = float(line.split()[1])
    return dt, compute, None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cache", required=True)
    ap.add_argument("--bspcsg", required=True)
    ap.add_argument("--meshes", default="/work/shared/meshes")
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("--tools", default="bspcsg,manifold,openscad,csgjs,jscad,bspcsg-scad,openscad-scad")
    ap.add_argument("--cases", default="")
    ap.add_argument("--reps", type=int, default=1)
    ap.add_argument("--work", default="", help="input/output folder (default CACHE/work)")
    a = ap.parse_args()
    work = a.work or os.path.join(a.cache, "work")
    os.makedirs(work, exist_ok=True)
    cases = make_cases(work, a.meshes)
    if a.cases:
        keep = a.cases.split(",")
        cases = [c for c in cases if any(k in c[0] for k in keep)]
    tools = a.tools.split(",")
    rows = []
    for name, op, inputs, scad in cases:
        base = None
        results = []
        for tool in tools:
            if tool.endswith("-scad") and scad is None:
                continue
            out = os.path.join(work, "%s_%s.off" % (tool, abs(hash(name)) % 100000))
            if os.path.exists(out):
                os.remove(out)
            runs, err = [], None
            for _ in range(a.reps):
                dt, comp, err = run_tool(tool, op, inputs, out, a, scad)
                runs.append((dt, comp))
                if err:
                    break
            runs.sort(key=lambda r: r[0])
            dt, comp = runs[len(runs) // 2]
            print("  %-40s %-9s %8.3f s %s" % (name, tool, dt, err or ""), file=sys.stderr)
            if err:
                results.append((tool, dt, comp, None, err))
                continue
            tri, closed, manifold, vol = check(out)
            results.append((tool, dt, comp, (tri, closed, manifold, vol), None))
            if tool == "bspcsg":
                base = (dt, comp)
        rows.append((name, op, results, base))
    print("| Case | Tool | Process CPU (s) | ÷ bspcsg | Compute CPU (s) | ÷ bspcsg | Triangles | "
          "Closed | Manifold | Volume |")
    print("|---|---|---:|---:|---:|---:|---:|---|---|---:|")
    fmt = lambda x: "–" if x is None else "%.3f" % x
    for name, op, results, base in rows:
        for tool, dt, comp, res, err in results:
            wr = "%.2f" % (dt / base[0]) if base and not err else "–"
            cr = ("%.2f" % (comp / base[1]) if base and base[1] and comp is not None and not err
                  else "–")
            if err:
                shown = err if "timeout" in err else "%.2f (%s)" % (dt, err)
                print("| %s | %s | %s | – | – | – | – | – | – | – |" % (name, tool, shown))
            else:
                tri, closed, manifold, vol = res
                print("| %s | %s | %.3f | %s | %s | %s | %d | %s | %s | %.6g |" % (
                    name, tool, dt, wr, fmt(comp), cr, tri, "yes" if closed else "NO",
                    "yes" if manifold else "NO", vol))


if __name__ == "__main__":
    main()
