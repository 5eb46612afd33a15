#!/usr/bin/env python3
"""tests/cli/independent_volume.py — checks `bspcsg boolean` on real meshes against an
independent implementation (PyPI manifold3d, double precision via Mesh64).

Writes MESH shifted by --shift to WORKDIR/shifted.obj (shortest round-trip decimals, so both
programs see the same doubles), runs `bspcsg boolean OP MESH shifted.obj -o WORKDIR/out.obj`,
checks that the output is a closed, consistently oriented manifold, and compares its volume with
manifold3d's volume of the same boolean. Exit 0 when the relative difference is <= --tolerance.
Test-only: the product never runs Python.
"""
import argparse
import os
import subprocess
import sys

import numpy as np


def read_obj(path):
    verts, tris = [], []
    with open(path, encoding="utf-8-sig") as f:
        for line in f:
            t = line.split()
            if not t:
                continue
            if t[0] == "v":
                verts.append([float(t[1]), float(t[2]), float(t[3])])
            elif t[0] == "f":
                idx = []
                for tok in t[1:]:
                    i = int(tok.split("/")[0])
                    idx.append(i - 1 if i > 0 else len(verts) + i)
                for k in range(2, len(idx)):  # fan triangulation
                    tris.append([idx[0], idx[k - 1], idx[k]])
    return np.array(verts, dtype=np.float64), np.array(tris, dtype=np.uint32)


def write_obj(path, verts, tris):
    with open(path, "w") as f:
        for v in verts:
            f.write("v %r %r %r\n" % (float(v[0]), float(v[1]), float(v[2])))
        for t in tris:
            f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))


def signed_volume(verts, tris):
    a, b, c = verts[tris[:, 0]], verts[tris[:, 1]], verts[tris[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def edge_problems(tris):
    """Number of directed edges not matched by exactly one opposite edge."""
    directed = {}
    for t in tris.tolist():
        for k in range(3):
            e = (t[k], t[(k + 1) % 3])
            directed[e] = directed.get(e, 0) + 1
    bad = 0
    for (a, b), n in directed.items():
        if n != 1 or directed.get((b, a), 0) != 1:
            bad += 1
    return bad


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bspcsg", required=True)
    ap.add_argument("--op", choices=["union", "difference", "intersection", "xor"], required=True)
    ap.add_argument("--mesh", required=True)
    ap.add_argument("--shift", type=float, nargs=3, default=[0.3, 0.1, 0.0])
    ap.add_argument("--tolerance", type=float, default=1e-6)
    ap.add_argument("--workdir", required=True)
    args = ap.parse_args()

    import manifold3d

    os.makedirs(args.workdir, exist_ok=True)
    va, ta = read_obj(args.mesh)
    vb = va + np.array(args.shift, dtype=np.float64)
    shifted = os.path.join(args.workdir, "shifted.obj")
    write_obj(shifted, vb, ta)
    vb, tb = read_obj(shifted)  # exactly what bspcsg reads

    out = os.path.join(args.workdir, "out.obj")
    if os.path.exists(out):
        os.remove(out)
    run = subprocess.run([args.bspcsg, "boolean", args.op, args.mesh, shifted, "-o", out],
                         capture_output=True, text=True)
    if run.returncode != 0:
        print("bspcsg failed (exit %d): %s" % (run.returncode, run.stderr.strip()))
        return 1
    vo, to = read_obj(out)
    ours = signed_volume(vo, to)
    bad = edge_problems(to)

    ma = manifold3d.Manifold(manifold3d.Mesh64(vert_properties=va, tri_verts=ta))
    mb = manifold3d.Manifold(manifold3d.Mesh64(vert_properties=vb, tri_verts=tb))
    result = {"union": lambda: ma + mb, "difference": lambda: ma - mb,
              "intersection": lambda: ma ^ mb,
              "xor": lambda: (ma - mb) + (mb - ma)}[args.op]()
    theirs = result.volume()
    rel = abs(ours - theirs) / abs(theirs) if theirs != 0 else abs(ours)
    print("op=%s bspcsg_volume=%.17g manifold3d_volume=%.17g relative=%.3g triangles=%d "
          "bad_edges=%d" % (args.op, ours, theirs, rel, len(to), bad))
    if bad:
        print("FAIL: output is not a closed, consistently oriented manifold")
        return 1
    if not rel <= args.tolerance:
        print("FAIL: relative volume difference %.3g > %.3g" % (rel, args.tolerance))
        return 1
    print("1 passed, 0 failed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
