#!/usr/bin/env bash
# The Python tests as a user meets the package: a virtual environment of its own
# (target/py-venv), `pip install ./halfcar-py` from this checkout (maturin comes from the
# registry as the build backend), then pytest run from outside the checkout, so that the
# installed module is what is tested. pandas is optional: if it cannot be installed, its tests
# are skipped, nothing else changes.
#
# HALFCAR_PY_PROFILE picks the cargo profile of the build: `dev` (the default here: the test
# builds of the workspace are reused, and the numbers are compared with the CLI inside the same
# module, so the profile does not change what is checked) or `release` (what a user's
# `pip install` builds, and what bench/bench.py measures).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
venv="$root/target/py-venv"
python="$venv/bin/python"
[ -x "$python" ] || python3 -m venv "$venv"
pip=("$python" -m pip --disable-pip-version-check --quiet)
"${pip[@]}" install pytest numpy "dask[distributed]"
"${pip[@]}" install pandas matplotlib || echo "pandas or matplotlib could not be installed: their tests are skipped"
MATURIN_PEP517_ARGS="--profile ${HALFCAR_PY_PROFILE:-dev}" \
  "${pip[@]}" install --no-deps --force-reinstall "$root/halfcar-py"
outside="$(mktemp -d)"
trap 'rm -rf "$outside"' EXIT
cd "$outside"
"$python" -m pytest -p no:cacheprovider -q "$root/halfcar-py/tests" "$@"
