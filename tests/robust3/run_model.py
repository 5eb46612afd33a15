#!/usr/bin/env python3
"""tests/robust3: runs one model of models/ through bspcsg and checks it against expected.json.

Usage: run_model.py BSPCSG NAME [--expected FILE] [--models DIR] [--tmp DIR]
(--models: the folder of NAME.scad, default models/ next to this script; tests/hostile4 uses it
with its own models and expected.json.)

Kinds of entries in expected.json (keyed by model name, the file models/NAME.scad):
  "solid": exit 0; the OFF output is a closed, consistently oriented 2-manifold (meshcheck.py);
           its volume within "rel_tol" of "volume"; the diagnostic lines on stderr (first line
           of each message, ECHO lines) exactly "diag"; with "formats", the model is also
           written to those formats in the same run (one fold) and each file is checked
           (GLB header and length, STL triangle count = OFF triangle count); with
           "same_for_jobs", runs with -j 1 and -j 2 must write byte-identical OFF files.
  "error": exit 1; the first stderr line exactly "first_line" (or matching the regular
           expression "first_line_re"); "diag_count" messages in all
           (when given); a pre-existing output file is left untouched and no temporary file is
           left next to it.
"disabled" (a reason) marks a known bug: CTest registers the test DISABLED.
Every run must be free of sanitizer reports and end within the CTest timeout.
{model} in expected texts is the model's path as given to bspcsg, {dir} its folder.
"""
import argparse
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import meshcheck  # noqa: E402

# First line of every message bspcsg prints: `path:L:C: error: ...`, `path: error: ...`,
# `error: ...`, `ECHO: ...`. Source excerpts and carets are the other lines.
DIAG = re.compile(r"^(ECHO:|DEPRECATED:|(\S+: )?(error|warning): |\S+:\d+:\d+: (error|warning): )")
SANITIZER = re.compile(r"(AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|runtime error:)")


def Fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def Run(cmd, cwd):
    env = dict(os.environ)
    env.setdefault("UBSAN_OPTIONS", "print_stacktrace=1")
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, env=env, timeout=300)
    return p.returncode, p.stderr.decode("utf-8", "replace")


def CheckGlb(path):
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 20 or data[:4] != b"glTF":
        Fail("%s: no glTF magic" % path)
    version, length = struct.unpack("<II", data[4:12])
    if version != 2 or length != len(data):
        Fail("%s: header version %d length %d, file %d bytes" % (path, version, length, len(data)))
    chunk_len, chunk_type = struct.unpack("<II", data[12:20])
    doc = json.loads(data[20:20 + chunk_len])
    if chunk_type != 0x4E4F534A or not doc.get("meshes"):
        Fail("%s: first chunk is not a JSON document with meshes" % path)


def StlTriangles(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:5] == b"solid" and b"facet" in data[:1000]:
        return data.count(b"facet normal")
    return struct.unpack("<I", data[80:84])[0]


def Main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bspcsg")
    ap.add_argument("name")
    ap.add_argument("--expected", default=os.path.join(HERE, "expected.json"))
    ap.add_argument("--models", default=os.path.join(HERE, "models"))
    ap.add_argument("--tmp")
    a = ap.parse_args()
    with open(a.expected) as f:
        exp = json.load(f)[a.name]
    model = os.path.join(os.path.abspath(a.models), a.name + ".scad")
    tmp = a.tmp or tempfile.mkdtemp(prefix="robust3_")
    if a.tmp:
        shutil.rmtree(tmp, ignore_errors=True)
        os.makedirs(tmp)
    out = os.path.join(tmp, a.name + ".off")
    cmd = [a.bspcsg, model, "-o", out]
    extra = exp.get("formats", [])
    for ext in extra:
        cmd += ["-o", os.path.join(tmp, a.name + "." + ext)]
    sentinel = b"a good file from an earlier build\n"
    if exp["kind"] == "error":
        with open(out, "wb") as f:
            f.write(sentinel)
    cmd += exp.get("args", [])
    rc, err = Run(cmd, tmp)
    lines = err.splitlines()
    subst = lambda s: s.replace("{model}", model).replace("{dir}", os.path.dirname(model))
    if SANITIZER.search(err):
        Fail("sanitizer report:\n" + err[:4000])
    diags = [l for l in lines if DIAG.match(l)]
    if exp["kind"] == "error":
        if rc != 1:
            Fail("exit code %d, expected 1; stderr:\n%s" % (rc, err[:2000]))
        first = lines[0] if lines else ""
        if "first_line_re" in exp:
            want = (exp["first_line_re"].replace("{model}", re.escape(model))
                    .replace("{dir}", re.escape(os.path.dirname(model))))
            if not re.search(want, first):
                Fail("first stderr line\n  got:  %r\n  want: /%s/" % (first, want))
        elif first != subst(exp["first_line"]):
            Fail("first stderr line\n  got:  %r\n  want: %r" % (first, subst(exp["first_line"])))
        if "diag_count" in exp and len(diags) != exp["diag_count"]:
            Fail("%d messages, expected %d:\n%s" % (len(diags), exp["diag_count"], "\n".join(diags)))
        with open(out, "rb") as f:
            if f.read() != sentinel:
                Fail("the failed build overwrote the existing output file")
        left = sorted(set(os.listdir(tmp)) - {os.path.basename(out)})
        if left:
            Fail("files left behind by a failed build: %s" % left)
        print("ok: exit 1, %s" % lines[0])
        return 0
    if rc != 0:
        Fail("exit code %d, expected 0; stderr:\n%s" % (rc, err[:2000]))
    want = [subst(l) for l in exp.get("diag", [])]
    if diags != want:
        Fail("diagnostics\n  got:  %s\n  want: %s" % (json.dumps(diags), json.dumps(want)))
    verts, faces = meshcheck.ReadOff(out)
    vol, problems = meshcheck.Check(verts, faces)
    if problems:
        Fail("%s is not a closed oriented 2-manifold: %s" % (out, problems[:5]))
    rel = abs(vol - exp["volume"]) / max(abs(exp["volume"]), 1e-300)
    if rel > exp["rel_tol"]:
        Fail("volume %.10g, expected %.10g (relative %.3g > %g, %s)" %
             (vol, exp["volume"], rel, exp["rel_tol"], exp.get("source", "")))
    tris = sum(len(f) - 2 for f in faces)
    for ext in extra:
        p = os.path.join(tmp, a.name + "." + ext)
        if ext == "glb":
            CheckGlb(p)
        elif ext == "stl":
            if StlTriangles(p) != tris:
                Fail("%s has %d triangles, the OFF %d" % (p, StlTriangles(p), tris))
    if exp.get("same_for_jobs"):
        # -j: the output must be byte-identical for every thread count (README).
        with open(out, "rb") as f:
            first = f.read()
        for jobs in ("1", "2"):
            again = os.path.join(tmp, "%s.j%s.off" % (a.name, jobs))
            rc2, err2 = Run([a.bspcsg, model, "-o", again, "-j", jobs] + exp.get("args", []), tmp)
            with open(again, "rb") as f:
                if rc2 != 0 or f.read() != first:
                    Fail("-j %s output differs from the default run's (exit %d)" % (jobs, rc2))
    print("ok: %d vertices, %d faces, volume %.10g (expected %.10g, relative %.2g)" %
          (len(verts), len(faces), vol, exp["volume"], rel))
    return 0


if __name__ == "__main__":
    sys.exit(Main())
