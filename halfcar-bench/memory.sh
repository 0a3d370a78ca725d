#!/usr/bin/env bash
# Peak memory of the runs that keep the most (issue 32, class 9): the maximum resident set size
# that `/usr/bin/time -v` reports for each, with its wall time and exit status, one line per
# case. `halfcar-bench/memory.sh [HALFCAR]` from the workspace root (default
# target/release/halfcar; build it with `cargo build --release -p halfcar-cli`). Every output
# goes to /dev/null, so the figures are the process's own, not a file's.
#
# `halfcar-bench/measure-all.sh` runs it in its sweep, and `measure-all.sh --memory` runs only
# it and writes its log into the section "Peak memory" of docs/performance.md.
set -euo pipefail

h=${1-target/release/halfcar}
if [ $# -gt 1 ]; then
  echo "memory.sh: one argument at most, the halfcar binary" >&2
  exit 2
fi
if ! [ -x "$h" ]; then
  echo "memory.sh: \`$h\`: no such program (cargo build --release -p halfcar-cli)" >&2
  exit 2
fi
tmp=$(mktemp -d)
trap 'rm -rf -- "$tmp"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# 64 axles 0.4 m apart, 12.6 m to -12.6 m from the centre of mass.
axles64=$(awk 'BEGIN { for (i = 0; i < 64; i++) printf "%s%.1f", (i ? "," : ""), 12.6 - 0.4 * i }')

# Runs `halfcar ARGS...` and prints the case's name, its peak RSS, wall time and exit status;
# the first line of its stderr after them when it failed (a refusal says why).
peak() {
  local name=$1
  shift
  local rc=0
  /usr/bin/time -v -o "$tmp/time" "$h" "$@" > /dev/null 2> "$tmp/err" || rc=$?
  local kb wall
  kb=$(awk -F': ' '/Maximum resident set size/ { print $2 }' "$tmp/time")
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ { print $2 }' "$tmp/time")
  awk -v n="$name" -v kb="$kb" -v w="$wall" -v rc="$rc" \
    'BEGIN { printf "%-34s %8.1f MiB  %10s wall  exit %d\n", n, kb / 1024, w, rc }'
  if [ "$rc" != 0 ]; then
    echo "    $(grep -v '^halfcar: warning' "$tmp/err" | head -1)"
  fi
  grep '^halfcar: warning: .*will take' "$tmp/err" | sed 's/^/    /' || true
}

echo "case                                 peak RSS          wall  status"
peak "simulate 4x4 t-end 2300 json" simulate --t-end 2300 --format json
peak "simulate 4x4 t-end 2300 csv" simulate --t-end 2300 --format csv
peak "simulate 64 axles t-end 190 json" simulate --axles="$axles64" --t-end 190 --format json
peak "simulate 64 axles t-end 190 plot" simulate --axles="$axles64" --t-end 190 --plot "$tmp/run.svg"
peak "frf 64 axles 1e5 points json" frf --axles="$axles64" --points 100000 --format json
peak "frf 64 axles 1e5 points csv" frf --axles="$axles64" --points 100000 --format csv
peak "simulate 64 axles exact C 1 s" simulate --axles="$axles64" --method exact --road iso8608:C --t-end 1 --format summary
