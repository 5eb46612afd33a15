#!/usr/bin/env python3
"""tests/robust3: the reference volume of a model, from OpenSCAD 2021.01 (Debian's `openscad`).

Usage: openscad_volume.py MODEL.scad [MODEL.scad ...]

Exports 3MF, not OFF/STL: OpenSCAD 2021.01 writes OFF and STL with 6 significant digits, 3MF
with 6 decimals, so a model of size ~20 gets 8 digits and its volume ~100x less noise. Prints
`name volume closed` per model (closed: meshcheck's edge test on the triangles). Used to record
the "openscad" volumes in expected.json; not run by CTest (the tests must not need OpenSCAD).
"""
import os
import re
import subprocess
import sys
import tempfile
import zipfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import meshcheck  # noqa: E402


def Volume3mf(path):
    with zipfile.ZipFile(path) as z:
        xml = z.read("3D/3dmodel.model").decode()
    verts, faces = [], []
    # One <object> per volume; indices are per object.
    for obj in re.findall(r"<mesh>(.*?)</mesh>", xml, re.S):
        base = len(verts)
        for x, y, z in re.findall(r'<vertex x="([^"]+)" y="([^"]+)" z="([^"]+)"', obj):
            verts.append((float(x), float(y), float(z)))
        for a, b, c in re.findall(r'<triangle v1="(\d+)" v2="(\d+)" v3="(\d+)"', obj):
            faces.append([base + int(a), base + int(b), base + int(c)])
    return meshcheck.Check(verts, faces)


def Main():
    for model in sys.argv[1:]:
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "ref.3mf")
            p = subprocess.run(["openscad", "-q", "-o", out, model], capture_output=True,
                               timeout=600, cwd=os.path.dirname(os.path.abspath(model)))
            name = os.path.basename(model)
            if p.returncode != 0 or not os.path.exists(out):
                print("%s openscad-failed rc=%d" % (name, p.returncode))
                continue
            vol, problems = Volume3mf(out)
            print("%s %.12g %s" % (name, vol, "closed" if not problems else "open:" + problems[0]))


if __name__ == "__main__":
    Main()
