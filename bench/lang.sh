#!/usr/bin/env bash
# Front-end speed: parse + evaluate a generated ~10 MB script, and a 10^6-iteration list
# comprehension, with `bspcsg SCRIPT` (no geometry). Prints a Markdown table (CPU seconds).
# Usage: bench/lang.sh [BSPCSG]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/compiler/cli/bspcsg}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$tmp/big.scad" <<'PY'
import sys
lines = []
size = 0
i = 0
while size < 10_000_000:
    s = (f"function f{i}(x, y = {i % 7}) = x * y + sin({i} * 3) - [1, 2, {i}][2] / (1 + y);\n"
         f"a{i} = f{i}({i}) + len(str(\"v\", {i}));\n")
    lines.append(s)
    size += len(s)
    i += 1
lines.append("echo(a0);\n")
open(sys.argv[1], "w").write("".join(lines))
PY
echo 'x = [for (i = [0 : 999998]) i * 2]; echo(len(x), x[999998]);' > "$tmp/lc.scad"
cpu() {  # user+sys CPU seconds of one run
  python3 - "$@" <<'PY'
import resource, subprocess, sys
subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
r = resource.getrusage(resource.RUSAGE_CHILDREN)
print(f"{r.ru_utime + r.ru_stime:.3f}")
PY
}
mb=$(python3 -c "import os; print(os.path.getsize('$tmp/big.scad') / 1e6)")
t1=$(cpu "$bin" "$tmp/big.scad")
t2=$(cpu "$bin" "$tmp/lc.scad")
echo "| workload | CPU (s) | rate |"
echo "|---|---|---|"
printf "| parse + evaluate %.1f MB script | %s | %.1f MB/s |\n" "$mb" "$t1" "$(python3 -c "print($mb / max($t1, 1e-9))")"
printf "| 999,999-iteration list comprehension (OpenSCAD caps a range at 10^6 - 1 elements) | %s | |\n" "$t2"
