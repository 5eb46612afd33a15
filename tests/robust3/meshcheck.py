#!/usr/bin/env python3
"""tests/robust3: reads an OFF mesh and checks it is a closed, consistently oriented 2-manifold.

Checks: every directed edge appears in exactly one face and its reverse in exactly one other
(so each undirected edge is in exactly two faces, oppositely oriented); no face repeats a
vertex. Vertices may share coordinates (two solids touching along an edge or at a vertex are
written with separate copies, so each stays a 2-manifold by index). Prints one JSON line (vertices, faces, volume,
problems) and exits 0 when the mesh is clean, 1 otherwise. Volume is the signed divergence sum
(positive for an outward-oriented solid).
"""
import json
import sys
from collections import Counter


def ReadOff(path):
    with open(path, "r", encoding="utf-8", errors="strict") as f:
        words = []
        for line in f:
            line = line.split("#", 1)[0]
            words.extend(line.split())
    if not words or words[0] != "OFF":
        raise ValueError("not an OFF file")
    nv, nf = int(words[1]), int(words[2])
    pos = 4
    verts = []
    for _ in range(nv):
        verts.append(tuple(float(w) for w in words[pos:pos + 3]))
        pos += 3
    faces = []
    for _ in range(nf):
        k = int(words[pos])
        faces.append([int(w) for w in words[pos + 1:pos + 1 + k]])
        pos += 1 + k
        # Optional colour after the indices (OpenSCAD never writes it, we never do): none here.
    return verts, faces


def Check(verts, faces):
    problems = []
    directed = Counter()
    for f in faces:
        if len(f) < 3:
            problems.append("face with %d vertices" % len(f))
        if len(set(f)) != len(f):
            problems.append("face repeats a vertex: %s" % f)
        for i in range(len(f)):
            a, b = f[i], f[(i + 1) % len(f)]
            if not (0 <= a < len(verts)):
                problems.append("index out of range: %d" % a)
                continue
            directed[(a, b)] += 1
    for (a, b), n in directed.items():
        if n != 1:
            problems.append("directed edge %d->%d used %d times" % (a, b, n))
        if directed.get((b, a), 0) != 1:
            problems.append("edge %d->%d has no single opposite" % (a, b))
    vol = 0.0
    for f in faces:
        p0 = verts[f[0]]
        for i in range(1, len(f) - 1):
            p1, p2 = verts[f[i]], verts[f[i + 1]]
            vol += (p0[0] * (p1[1] * p2[2] - p1[2] * p2[1]) - p0[1] * (p1[0] * p2[2] - p1[2] * p2[0]) +
                    p0[2] * (p1[0] * p2[1] - p1[1] * p2[0]))
    return vol / 6.0, problems


def Main():
    verts, faces = ReadOff(sys.argv[1])
    vol, problems = Check(verts, faces)
    unused = len(verts) - len({i for f in faces for i in f})
    if unused:
        problems.append("%d unused vertices" % unused)
    dup = sum(n - 1 for n in Counter(verts).values() if n > 1)
    print(json.dumps({"vertices": len(verts), "faces": len(faces), "volume": vol,
                      "duplicate_positions": dup,
                      "problems": problems[:10], "problem_count": len(problems)}))
    return 0 if not problems else 1


if __name__ == "__main__":
    sys.exit(Main())
