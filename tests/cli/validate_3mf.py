#!/usr/bin/env python3
"""tests/cli/validate_3mf.py — bspcsg's .3mf read by lib3mf (the 3MF Consortium's library, PyPI)
in strict mode: no warnings, one mesh object with the vertex and triangle counts of bspcsg's .off
of the same model, manifold and oriented by lib3mf's own check, one base material per color.
Prints "1 passed, 0 failed" on success (CTest's pass pattern)."""
import argparse, os, subprocess, sys

import lib3mf

ap = argparse.ArgumentParser()
ap.add_argument("--bspcsg", required=True)
ap.add_argument("--model", required=True)
ap.add_argument("--workdir", required=True)
ap.add_argument("--materials", type=int, required=True)
a = ap.parse_args()
os.makedirs(a.workdir, exist_ok=True)
out3mf, outoff = os.path.join(a.workdir, "m.3mf"), os.path.join(a.workdir, "m.off")
subprocess.run([a.bspcsg, a.model, "-o", out3mf, "-o", outoff, "-q"], check=True)
with open(outoff) as f:
    head = f.read().split()
nv, nf = int(head[1]), int(head[2])  # bspcsg's OFF holds the same triangles

problems = []
wrapper = lib3mf.get_wrapper()
model = wrapper.CreateModel()
reader = model.QueryReader("3mf")
reader.SetStrictModeActive(True)
reader.ReadFromFile(out3mf)
for i in range(reader.GetWarningCount()):
    problems.append("lib3mf warning: %s" % (reader.GetWarning(i),))
meshes = []
it = model.GetMeshObjects()
while it.MoveNext():
    meshes.append(it.GetCurrentMeshObject())
if len(meshes) != 1:
    problems.append("%d mesh objects, expected 1" % len(meshes))
else:
    m = meshes[0]
    if (m.GetVertexCount(), m.GetTriangleCount()) != (nv, nf):
        problems.append("counts %d/%d, the .off has %d/%d" %
                        (m.GetVertexCount(), m.GetTriangleCount(), nv, nf))
    if not m.IsManifoldAndOriented():
        problems.append("lib3mf: not manifold and oriented")
groups = []
it = model.GetBaseMaterialGroups()
while it.MoveNext():
    groups.append(it.GetCurrentBaseMaterialGroup().GetCount())
if groups != [a.materials]:
    problems.append("base materials %s, expected [%d]" % (groups, a.materials))
for p in problems:
    print("FAIL:", p)
print("%d passed, %d failed" % (0 if problems else 1, 1 if problems else 0))
sys.exit(1 if problems else 0)
