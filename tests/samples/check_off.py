#!/usr/bin/env python3
"""Checks OFF meshes: every directed edge used once and matched by its reverse once (closed,
consistently oriented 2-manifold); prints triangles and volume; exit 1 on any bad edge or a
non-positive volume."""
import collections
import sys

status = 0
for path in sys.argv[1:]:
    t = open(path).read().split()
    nv, nf = int(t[1]), int(t[2])
    i = 4
    V = [tuple(map(float, t[i + 3 * k:i + 3 * k + 3])) for k in range(nv)]
    i += 3 * nv
    E = collections.Counter()
    vol = 0.0
    nt = 0
    for _ in range(nf):
        n = int(t[i])
        f = list(map(int, t[i + 1:i + 1 + n]))
        i += 1 + n
        for j in range(n):
            E[(f[j], f[(j + 1) % n])] += 1
        for j in range(1, n - 1):
            a, b, c = V[f[0]], V[f[j]], V[f[j + 1]]
            vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                    a[2] * (b[0] * c[1] - b[1] * c[0])) / 6
            nt += 1
    bad = sum(1 for (a, b), c in E.items() if c != 1 or E.get((b, a), 0) != 1)
    print(f"{path}: {nt} triangles, volume {vol:.6f}, bad edges {bad}")
    if bad or vol <= 0 or nt == 0:
        status = 1
sys.exit(status)
