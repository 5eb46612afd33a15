#!/usr/bin/env python3
"""tests/lang/run_case.py — runs one language-conformance script through bspcsg and compares its
diagnostics with the output OpenSCAD 2021.01 produced for the same script (see README.md).

Modes:
  run_case.py --normalise < stderr            filter/normalise a diagnostic stream (used by
                                              make_expected.sh on OpenSCAD's stderr)
  run_case.py --openscad-args CASE.scad         print the `// args:` words, NUL-separated
  run_case.py --bspcsg BIN case CASE.scad EXPECTED.out
                                              exact comparison (ECHO/WARNING/DEPRECATED/ERROR
                                              lines) plus the exit-code class
  run_case.py --bspcsg BIN error CASE.scad REFERENCE.out
                                              hostile-input check: no crash, bounded time,
                                              `file:line:col: error: ` with OpenSCAD's line
"""
import argparse
import difflib
import os
import re
import shutil
import subprocess
import sys
import tempfile

# Lines OpenSCAD prints about the language; everything else (rendering, caches, timing, TRACE
# back-traces, "Can't parse file" trailers) is dropped.
KEPT_PREFIXES = ("ECHO:", "WARNING:", "DEPRECATED:", "ERROR:")
# Geometry/timing chatter that must never take part in the comparison, even if prefixed.
DROPPED_SUBSTRINGS = (
    "Geometries in cache", "Geometry cache", "CGAL Cache", "CGAL cache", "Rendering",
    "Total rendering time", "Compiling design", "Parsing design", "Top level object",
    "Current top level object", "Normalized CSG tree", "Saved backup", "Rendering Polygon Mesh",
)
# `in file some/dir/name.scad, line 7` -> `in file name.scad, line 7`
IN_FILE_RE = re.compile(r"in file ([^,]*), line")
# ` in file F, line N` at the end of a message
LOCATION_SUFFIX_RE = re.compile(r" in file [^,]*, line \d+$")
# bspcsg's own diagnostic form `path:LINE:COL: error: message` (and warning) -> OpenSCAD form.
OWN_DIAG_RE = re.compile(r"^(.*?):(\d+):(\d+): (error|warning): (.*)$")
ARG_WORD_RE = re.compile(r'(?:"(?:\\.|[^"\\])*"|[^\s"])+')
OWN_BARE_RE = re.compile(r"^(error|warning): (.*)$")
# Seconds a single case may run before it counts as a hang (CTest's TIMEOUT is 20).
CASE_TIME_LIMIT = 18


def own_kind(tag, msg):
    """OpenSCAD's prefix for a bspcsg `error:`/`warning:` message (`warning: DEPRECATED: x` is
    OpenSCAD's `DEPRECATED: x`)."""
    if msg.startswith("DEPRECATED: "):
        return "DEPRECATED", msg[len("DEPRECATED: "):]
    return ("ERROR" if tag == "error" else "WARNING"), msg


def normalise(text):
    out = []
    for raw in text.splitlines():
        line = raw.rstrip("\r\n").rstrip()
        m = OWN_DIAG_RE.match(line)
        bare = OWN_BARE_RE.match(line)
        if m:
            kind, msg = own_kind(m.group(4), m.group(5))
            line = "%s: %s in file %s, line %s" % (kind, msg, os.path.basename(m.group(1)),
                                                   m.group(2))
        elif bare:  # bspcsg's location-less form `warning: MSG` / `error: MSG`
            line = "%s: %s" % own_kind(bare.group(1), bare.group(2))
        if not line.startswith(KEPT_PREFIXES):
            continue
        if any(s in line for s in DROPPED_SUBSTRINGS):
            continue
        line = IN_FILE_RE.sub(lambda mm: "in file %s, line" % os.path.basename(mm.group(1)), line)
        out.append(line)
    return out


def header_args(path, key):
    """Arguments from a leading comment `// args: -D x=5 -D s="a"` (given to OpenSCAD and
    bspcsg) or `// bspcsg-args: -o {tmp}/out.stl` (bspcsg only) in the first three lines."""
    with open(path, encoding="utf-8", errors="replace") as f:
        head = [f.readline() for _ in range(3)]
    for line in head:
        m = re.match(r"\s*//\s*%s:(.*)$" % re.escape(key), line)
        if m:
            # Words split at blanks; a double-quoted part (an OpenSCAD string) stays in its word
            # with its quotes, since `-D s="a"` must reach the program as `s="a"`.
            return ARG_WORD_RE.findall(m.group(1))
    return []


def case_args(path):
    return header_args(path, "args") + header_args(path, "bspcsg-args")


def read_expected(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = f.read().splitlines()
    exit_code = 0
    if lines and lines[-1].startswith("EXIT: "):
        exit_code = int(lines[-1][6:])
        lines = lines[:-1]
    return lines, exit_code


def run(binary, script, extra):
    """Runs bspcsg from the script's folder (include/use paths resolve like OpenSCAD's)."""
    cmd = [binary] + extra + [os.path.basename(script)]
    try:
        proc = subprocess.run(cmd, cwd=os.path.dirname(os.path.abspath(script)),
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              timeout=CASE_TIME_LIMIT)
    except subprocess.TimeoutExpired:
        return None, "", ""
    return (proc.returncode, proc.stdout.decode("utf-8", "replace"),
            proc.stderr.decode("utf-8", "replace"))


def match_locations(got, want):
    """OpenSCAD prints some messages without a location (`Can't open library 'x'.`, children
    index warnings); bspcsg always gives one. A got line whose text without its trailing
    ` in file F, line N` equals such an expected line counts as that line."""
    wanted = set(want)
    unlocated = set(l for l in want if not IN_FILE_RE.search(l))
    out = []
    for line in got:
        bare = LOCATION_SUFFIX_RE.sub("", line)
        out.append(bare if line not in wanted and bare in unlocated else line)
    return out


def expects_failure(lines, exit_code):
    # OpenSCAD 2021.01 exits 0 after a run-time ERROR when exporting CSG (assert, recursion);
    # bspcsg must report every ERROR with a non-zero exit, so an ERROR line also means "fails".
    return exit_code != 0 or any(l.startswith("ERROR:") for l in lines)


def define_locations(err, script):
    """bspcsg names the k-th -D expression `<command line -D k>:1:COL`; OpenSCAD appends
    "\n\x03\n" and one line per -D to the main file, so it says line (newlines + 2 + k) of the
    script: bspcsg's form is rewritten to that for the comparison."""
    with open(script, "rb") as f:
        newlines = f.read().count(b"\n")
    return re.sub(r"^<command line -D (\d+)>:1:(\d+): ",
                  lambda m: "%s:%d:%s: " % (os.path.basename(script),
                                            newlines + 2 + int(m.group(1)), m.group(2)),
                  err, flags=re.M)


def check_case(binary, script, expected_path):
    want, want_exit = read_expected(expected_path)
    code, _, err = run(binary, script, case_args(script))
    if code is None:
        print("FAIL: timed out after %d s" % CASE_TIME_LIMIT)
        return 1
    got = match_locations(normalise(define_locations(err, script)), want)
    ok = True
    if got != want:
        ok = False
        print("FAIL: diagnostics differ from OpenSCAD 2021.01 (expected vs bspcsg):")
        sys.stdout.writelines(difflib.unified_diff(
            [l + "\n" for l in want], [l + "\n" for l in got],
            os.path.basename(expected_path), "bspcsg " + os.path.basename(script)))
    want_fail = expects_failure(want, want_exit)
    if code < 0 or code >= 128:
        ok = False
        print("FAIL: bspcsg crashed (exit %d)" % code)
    elif (code != 0) != want_fail:
        ok = False
        print("FAIL: exit code %d, expected %s" % (code, "non-zero" if want_fail else "0"))
    if not ok:
        print("--- raw bspcsg stderr ---")
        print(err, end="")
        return 1
    print("ok: %d lines, exit %d" % (len(got), code))
    return 0


def check_error(binary, script, reference_path):
    # A script bspcsg runs with `-o` is judged against OpenSCAD's STL export when recorded.
    stl_reference = reference_path[:-4] + ".stl.out"
    if os.path.exists(stl_reference):
        reference_path = stl_reference
    want, want_exit = read_expected(reference_path)
    tmp = tempfile.mkdtemp(prefix="bspcsg-lang-")
    extra = [a.replace("{tmp}", tmp) for a in case_args(script)]
    try:
        return judge_error(script, want, want_exit, *run(binary, script, extra), tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def judge_error(script, want, want_exit, code, out, err, tmp):
    ok = True
    if code is None:
        print("FAIL: no result within %d s" % CASE_TIME_LIMIT)
        return 1
    if code < 0 or code >= 128:
        ok = False
        print("FAIL: bspcsg crashed (exit %d)" % code)
    must_fail = expects_failure(want, want_exit)
    if must_fail and code == 0:
        ok = False
        print("FAIL: exit 0, but OpenSCAD 2021.01 fails on this script")
    # Every failure, expected or not, must be diagnosed as `file:line:col: error: `.
    if must_fail or code != 0:
        line = None
        for l in want:
            m = re.search(r"line (\d+)", l)
            if l.startswith("ERROR:") and m:
                line = m.group(1)
                break
        # `// error-line: N` names a second acceptable line where OpenSCAD's is past the
        # construct (unterminated string/comment/block: OpenSCAD reports the end of the file).
        lines = [line] if line else []
        own = header_args(script, "error-line")
        lines += own
        name = re.escape(os.path.basename(script))
        pat = re.compile(r"^(.*/)?%s:(%s):\d+: error: " % (
            name, "|".join(lines) if lines else r"\d+"), re.M)
        # OpenSCAD appends "\n\x03\n" and one line per -D to the main file: an error on line
        # (newlines + 2 + k) is about the k-th -D, which bspcsg names `<command line -D k>:1:COL`.
        with open(script, "rb") as f:
            newlines = f.read().count(b"\n")
        define = [int(l) - newlines - 2 for l in lines if int(l) > newlines + 2]
        if define:
            pat = re.compile(r"^(.*/)?%s:(%s):\d+: error: |^<command line -D %d>:1:\d+: error: "
                             % (name, "|".join(lines), define[0]), re.M)
        line = "|".join(lines) if lines else None
        if not pat.search(err):
            ok = False
            print("FAIL: no `%s:%s:COL: error: ` line" % (os.path.basename(script),
                                                         line if line else "LINE"))
    if code == 0:
        # A successful run prints OpenSCAD's echo lines and writes the requested output file.
        want_echo = [l for l in want if l.startswith("ECHO:")]
        got_echo = [l for l in normalise(err) if l.startswith("ECHO:")]
        if got_echo != want_echo:
            ok = False
            print("FAIL: ECHO lines differ from OpenSCAD 2021.01: %s" % got_echo)
        if any("{tmp}" in a for a in case_args(script)):
            written = [f for f in os.listdir(tmp) if os.path.getsize(os.path.join(tmp, f)) > 0]
            if not written:
                ok = False
                print("FAIL: exit 0 but no output file was written")
    # A failed run must not leave an output file behind.
    if code != 0 and os.listdir(tmp):
        ok = False
        print("FAIL: output left behind after a failure: %s" % os.listdir(tmp))
    if not ok:
        print("--- OpenSCAD 2021.01 reference ---")
        print("\n".join(want + ["EXIT: %d" % want_exit]))
        print("--- raw bspcsg stderr (exit %d) ---" % code)
        print(err, end="")
        return 1
    print("ok: exit %d" % code)
    return 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--normalise", action="store_true")
    ap.add_argument("--openscad-args", metavar="SCRIPT",
                    help="print the script's `// args:` as NUL-separated words")
    ap.add_argument("--bspcsg")
    ap.add_argument("mode", nargs="?", choices=["case", "error"])
    ap.add_argument("script", nargs="?")
    ap.add_argument("expected", nargs="?")
    a = ap.parse_args()
    if a.normalise:
        text = sys.stdin.buffer.read().decode("utf-8", "replace")
        sys.stdout.write("".join(l + "\n" for l in normalise(text)))
        return 0
    if a.openscad_args:
        sys.stdout.write("".join(w + "\0" for w in header_args(a.openscad_args, "args")))
        return 0
    if not (a.bspcsg and a.mode and a.script and a.expected):
        ap.error("need --bspcsg BIN MODE SCRIPT EXPECTED")
    if a.mode == "case":
        return check_case(a.bspcsg, a.script, a.expected)
    return check_error(a.bspcsg, a.script, a.expected)


if __name__ == "__main__":
    sys.exit(main())
