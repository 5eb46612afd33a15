#!/usr/bin/env bash
# tests/cli/setup_python.sh VENV_DIR — creates a Python venv (with $PYTHON, default python3)
# holding manifold3d and numpy for the independent-volume test (tests/cli/independent_volume.py)
# and lib3mf for the 3MF reader check (tests/cli/validate_3mf.py).
# Idempotent; exits non-zero when python3, venv or PyPI is unavailable (the test is then not
# registered).
set -euo pipefail
venv="${1:?usage: setup_python.sh VENV_DIR}"
if [ -x "$venv/bin/python" ] && "$venv/bin/python" -c "import manifold3d, numpy, lib3mf" 2>/dev/null; then
  exit 0
fi
"${PYTHON:-python3}" -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check "manifold3d>=3.0" numpy lib3mf
"$venv/bin/python" -c "import manifold3d, numpy, lib3mf"
