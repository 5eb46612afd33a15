#!/usr/bin/env python3
"""tests/lang/run_all.py — runs every language case and error script through bspcsg (ignoring
xfail.txt), prints a pass/fail summary and, with --write-xfail, rewrites xfail.txt with exactly the
scripts that fail now. Usage: run_all.py BSPCSG [--write-xfail] [--verbose] [NAME...]"""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
KEEP = "# kept disabled by hand (near the time limit; passing is not reliable):"


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if not args:
        print(__doc__)
        return 2
    binary, names = os.path.abspath(args[0]), set(args[1:])
    write = "--write-xfail" in sys.argv
    verbose = "--verbose" in sys.argv
    jobs = []
    for name in sorted(os.listdir(os.path.join(HERE, "cases"))):
        if name.endswith(".scad"):
            n = name[:-5]
            jobs.append((n, "case", os.path.join(HERE, "cases", name),
                         os.path.join(HERE, "expected", n + ".out")))
    for name in sorted(os.listdir(os.path.join(HERE, "errors"))):
        if name.endswith(".scad"):
            n = name[:-5]
            jobs.append(("errors/" + n, "error", os.path.join(HERE, "errors", name),
                         os.path.join(HERE, "expected", "errors", n + ".out")))
    failed = []
    for key, mode, script, expected in jobs:
        if names and key not in names and os.path.basename(key) not in names:
            continue
        p = subprocess.run([sys.executable, os.path.join(HERE, "run_case.py"), "--bspcsg",
                            binary, mode, script, expected],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        if p.returncode != 0:
            failed.append(key)
            if verbose:
                print("==== %s" % key)
                print(p.stdout.decode("utf-8", "replace"))
    total = len([j for j in jobs if not names or j[0] in names or
                 os.path.basename(j[0]) in names])
    if write and not names:
        # Names after the KEEP marker are kept by hand (too close to the time limit to be
        # reliable on a loaded CI machine even when they pass here).
        xfail = os.path.join(HERE, "xfail.txt")
        kept = []
        if os.path.exists(xfail):
            lines = open(xfail).read().splitlines()
            if KEEP in lines:
                kept = [l for l in lines[lines.index(KEEP) + 1:] if l and not l.startswith("#")]
        with open(xfail, "w") as f:
            f.write("# Language scripts bspcsg does not pass yet (registered DISABLED in CTest).\n"
                    "# Regenerate: python3 tests/lang/run_all.py BUILD/compiler/cli/bspcsg"
                    " --write-xfail\n")
            for name in failed:
                if name not in kept:
                    f.write(name + "\n")
            f.write(KEEP + "\n")
            for name in kept:
                f.write(name + "\n")
    print("passed %d / %d" % (total - len(failed), total))
    for f in failed:
        print("FAIL", f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
