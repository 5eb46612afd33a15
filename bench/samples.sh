#!/usr/bin/env bash
# bench/samples.sh — end-to-end compile of every sample with bspcsg, with OpenSCAD 2021.01
# (Debian's `openscad`, the same script) and with Manifold (PyPI manifold3d, the same CSG tree
# through bench/manifold_csg.py), side by side in one run; prints one Markdown table.
# manifold3d is pinned to 3.5.5: 4.0.0 tessellates offset() differently (snowflake: 1524
# triangles and +1.1e-4 volume against OpenSCAD's and our 1412), so its numbers would not be
# the same workload.
# Usage: bench/samples.sh [BSPCSG] [RUNS]     (default build/compiler/cli/bspcsg, 3 runs)
# Env:   MANIFOLD_VENV  the venv holding manifold3d + numpy, created and filled here when missing
#                       (default: <bspcsg's build dir>/peers-cache/venv, as bench/peers/run.sh)
#
# Times are CPU seconds (user + sys of the process, from wait4; the machine is shared, so wall
# time measures the neighbours too), median of RUNS runs:
#   bspcsg      `bspcsg S.bspcsg -o S.stl`, the whole process (start-up, parse, evaluate, fold,
#               write); "fold" is the sum of the phase times `--stats` prints (lower, build,
#               merge, boundary, mesh: CSG tree to mesh, no parse and no file writing), median
#               of RUNS separate `--stats` runs; these are wall-clock (steady_clock) times.
#   OpenSCAD    `openscad -o S.stl S.scad`, the whole process.
#   Manifold    manifold_csg.py on the `.csg` tree bspcsg writes: parsed tree to mesh inside one
#               process pinned to one CPU (so oneTBB runs one thread); Python start-up, the
#               import and the .csg parsing are not counted (see manifold_csg.py).
# Triangles: bspcsg's `--stats` output count, the facets of OpenSCAD's STL, Manifold's num_tri.
# Volume check: Manifold's volume against the volume of bspcsg's .off output (divergence theorem),
# and the symmetric difference (Manifold − bspcsg) ∪ (bspcsg − Manifold) by Manifold's booleans,
# both relative to bspcsg's volume. The .csg prints numbers with 6 significant digits (as
# OpenSCAD's does), so ~1e-7 is the floor.
set -euo pipefail
bin=${1:-}
[ -n "$bin" ] && bin=$(realpath "$bin")  # given relative to the caller's folder
cd "$(dirname "$0")/.."
bin=${bin:-build/compiler/cli/bspcsg}
runs=${2:-3}
[ -x "$bin" ] || { echo "samples.sh: error: $bin missing (build the bspcsg target)" >&2; exit 1; }
command -v openscad >/dev/null || { echo "samples.sh: error: openscad missing (run scripts/setup.sh)" >&2; exit 1; }
build=$(cd "$(dirname "$bin")/../.." && pwd)
venv=${MANIFOLD_VENV:-$build/peers-cache/venv}
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
fi
if ! "$venv/bin/python" -c "import importlib.metadata as m, numpy; assert m.version('manifold3d') == '3.5.5'" 2>/dev/null; then
  "$venv/bin/pip" install -q manifold3d==3.5.5 numpy >&2 ||
    echo "samples.sh: warning: could not install manifold3d: the Manifold column is n/a" >&2
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# cpu_wall CMD...: "CPU_SECONDS WALL_SECONDS EXIT_CODE" of one run (output discarded).
cpu_wall() {
  python3 -c '
import os, subprocess, sys, time
t = time.perf_counter()
p = subprocess.Popen(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
_, status, ru = os.wait4(p.pid, 0)
p.returncode = os.waitstatus_to_exitcode(status)
print("%.6f %.6f %d" % (ru.ru_utime + ru.ru_stime, time.perf_counter() - t, p.returncode))
' "$@"
}
# median_runs CMD...: "MEDIAN_CPU MEDIAN_WALL WORST_EXIT_CODE" over $runs runs.
median_runs() {
  for _ in $(seq "$runs"); do cpu_wall "$@"; done | python3 -c '
import sys
rows = [l.split() for l in sys.stdin]
med = lambda xs: sorted(xs)[(len(xs) - 1) // 2]
print(med([float(r[0]) for r in rows]), med([float(r[1]) for r in rows]), max(int(r[2]) for r in rows))'
}

load0=$(cut -d' ' -f1-3 /proc/loadavg)
results="$tmp/results.jsonl"
: >"$results"
cp samples/*.off "$tmp/" 2>/dev/null || true
for f in samples/*.bspcsg; do
  n=$(basename "$f" .bspcsg)
  echo "samples.sh: $n" >&2
  cp "$f" "$tmp/$n.scad"
  read -r ours ours_wall ours_rc < <(median_runs "$bin" "$f" -o "$tmp/$n.stl")
  stats=$(for _ in $(seq "$runs"); do "$bin" "$f" -o "$tmp/$n.off" --stats 2>&1 || true; done)
  "$bin" "$f" -o "$tmp/$n.csg" 2>/dev/null || true
  read -r theirs theirs_wall theirs_rc < <(median_runs timeout 600 openscad -o "$tmp/$n.os.stl" "$tmp/$n.scad")
  os_tris=$(grep -c '^ *facet normal' "$tmp/$n.os.stl" 2>/dev/null || true)
  if [ -s "$tmp/$n.csg" ] && "$venv/bin/python" -c "import manifold3d" 2>/dev/null; then
    mf=$("$venv/bin/python" bench/manifold_csg.py "$tmp/$n.csg" --reps "$runs" --base-dir samples \
           --compare "$tmp/$n.off" 2>"$tmp/$n.mf.err" ||
         python3 -c 'import json,sys; print(json.dumps({"status": "error", "reason": sys.argv[1]}))' \
           "$(tail -1 "$tmp/$n.mf.err")")
  else
    mf='{"status": "n/a", "reason": "no .csg or no manifold3d"}'
  fi
  python3 -c '
import json, re, sys
n, ours, ours_wall, ours_rc, theirs, theirs_wall, theirs_rc, os_tris, stats, mf = sys.argv[1:]
tris = re.search(r"output (\d+) triangles", stats)
folds = sorted(sum(float(x) for x in re.findall(r"([0-9.]+)s", line))
               for line in re.findall(r"stats: time (.*)", stats))
fold = folds[(len(folds) - 1) // 2] if folds else None
print(json.dumps({"sample": n, "bspcsg": float(ours), "bspcsg_wall": float(ours_wall),
                  "bspcsg_rc": int(ours_rc), "fold": fold,
                  "bspcsg_tris": int(tris.group(1)) if tris else None,
                  "openscad": float(theirs), "openscad_wall": float(theirs_wall),
                  "openscad_rc": int(theirs_rc), "openscad_tris": int(os_tris or 0),
                  "manifold": json.loads(mf)}))
' "$n" "$ours" "$ours_wall" "$ours_rc" "$theirs" "$theirs_wall" "$theirs_rc" "$os_tris" "$stats" "$mf" >>"$results"
done
load1=$(cut -d' ' -f1-3 /proc/loadavg)

mver=$("$venv/bin/python" -c 'import importlib.metadata as m; print(m.version("manifold3d"))' 2>/dev/null || echo "not installed")
echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); load average $load0 at the start, $load1 at the end; $(openscad --version 2>&1 | head -1); manifold3d $mver; $("$bin" --version 2>/dev/null | head -1) (binary of $(date -u -r "$bin" '+%F %H:%M UTC'), tree at $(git rev-parse --short HEAD 2>/dev/null || echo '?')). CPU seconds, median of $runs runs."
echo
python3 - "$results" <<'EOF'
import json, statistics, sys

rows = [json.loads(l) for l in open(sys.argv[1])]
print("| sample | bspcsg (s) | bspcsg fold (s, wall) | OpenSCAD 2021.01 (s) | Manifold (s) | OpenSCAD ÷ bspcsg"
      " | Manifold ÷ bspcsg | triangles bspcsg / OpenSCAD / Manifold | volume check (rel. Δvolume, rel. sym. diff.) |")
print("|---|---:|---:|---:|---:|---:|---:|---|---|")
os_ratio, mf_ratio = [], []


def T(x):
    if x == 0:
        return "< 0.001"  # below the millisecond resolution of --stats
    return "%.3f" % x if x >= 0.001 else "%.4f" % x


for r in rows:
    m = r["manifold"]
    ok = r["bspcsg_rc"] == 0
    ours = T(r["bspcsg"]) if ok else "error (exit %d)" % r["bspcsg_rc"]
    fold = T(r["fold"]) if ok and r["fold"] is not None else "–"
    theirs = T(r["openscad"]) if r["openscad_rc"] == 0 else "failed (exit %d)" % r["openscad_rc"]
    ratio_os = ratio_mf = "–"
    if ok and r["openscad_rc"] == 0:
        os_ratio.append(r["openscad"] / r["bspcsg"])
        ratio_os = "%.1f×" % os_ratio[-1]
    if m["status"] == "ok":
        mf = T(m["cpu"])
        if ok:
            mf_ratio.append(m["cpu"] / r["bspcsg"])
            ratio_mf = "%.2f" % mf_ratio[-1]
        mtris = str(m["triangles"])
        check = "%.1e, %s" % (m["rel_volume_diff"], "%.1e" % m["rel_sym_diff"]
                              if "rel_sym_diff" in m else "– (%s)" % m.get("ref_status", "?"))
    else:
        mf, mtris, check = "%s: %s" % (m["status"], m["reason"]), "–", "–"
    tris = "%s / %s / %s" % (r["bspcsg_tris"], r["openscad_tris"] or "–", mtris)
    print("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" %
          (r["sample"], ours, fold, theirs, mf, ratio_os, ratio_mf, tris, check))
print()
if os_ratio:
    print("Median OpenSCAD ÷ bspcsg: %.1f× (%.1f× to %.1f×, %d samples)." %
          (statistics.median(os_ratio), min(os_ratio), max(os_ratio), len(os_ratio)))
if mf_ratio:
    print("Median Manifold ÷ bspcsg: %.2f (%.2f to %.2f, %d samples; above 1 means bspcsg is"
          " faster); bspcsg faster on %d." %
          (statistics.median(mf_ratio), min(mf_ratio), max(mf_ratio), len(mf_ratio),
           sum(1 for x in mf_ratio if x > 1)))
EOF
