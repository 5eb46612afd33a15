#!/usr/bin/env python3
"""bench/peers/run_manifold.py — one boolean with Manifold (PyPI manifold3d).
Usage: run_manifold.py union|intersection|difference OUT.off IN.off... (folded left to right;
an n-ary union goes through Manifold.batch_boolean). One thread: the module's oneTBB sizes its
pool from the CPU affinity mask, so the process is pinned to one CPU before the import (as
bench/manifold_csg.py does); PEERS_MANIFOLD_THREADS=0 leaves it all of them."""
import os
import sys

if os.environ.get("PEERS_MANIFOLD_THREADS", "1") != "0":
    os.sched_setaffinity(0, sorted(os.sched_getaffinity(0))[:1])

import numpy as np  # noqa: E402
from manifold3d import Manifold, OpType  # noqa: E402

sys.path.insert(0, __import__("os").path.dirname(__file__))
from peers import read_mesh, triangulate  # noqa: E402


def build(v, f):
    # Mesh64 (MeshGL64) keeps the input doubles; Mesh would round them to float32.
    from manifold3d import Mesh64
    return Manifold(Mesh64(vert_properties=np.asarray(v, dtype=np.float64),
                           tri_verts=np.asarray(triangulate(f), dtype=np.uint64)))


def main():
    import time
    op, out, inputs = sys.argv[1], sys.argv[2], sys.argv[3:]
    parsed = [read_mesh(p) for p in inputs]
    t0 = time.process_time()
    ms = [build(v, f) for v, f in parsed]
    if op == "union":
        r = Manifold.batch_boolean(ms, OpType.Add)
    elif op == "intersection":
        r = Manifold.batch_boolean(ms, OpType.Intersect)
    else:
        r = Manifold.batch_boolean(ms, OpType.Subtract)
    mesh = r.to_mesh()
    v = np.asarray(mesh.vert_properties)[:, :3]
    t = np.asarray(mesh.tri_verts)
    print("PEER_COMPUTE %.6f" % (time.process_time() - t0), file=sys.stderr)
    with open(out, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(v), len(t)))
        for p in v:
            f.write("%r %r %r\n" % (float(p[0]), float(p[1]), float(p[2])))
        for tri in t:
            f.write("3 %d %d %d\n" % (tri[0], tri[1], tri[2]))


if __name__ == "__main__":
    main()
