#!/usr/bin/env bash
# The paired benchmark of issue 19: the CLI's long run against the same run in plain C
# (`halfcar-bench/reference/long_run.c`), `halfcar-bench/long-run.sh [RUNS]` from the workspace
# root (RUNS >= 9, default 9). Builds both, checks once that they compute the same run, then
# times RUNS runs of each in wall time, alternating C and CLI so that both meet the same load,
# and prints each pair, the medians and the spreads. Builds the C program in a temporary
# directory, never in the source tree.
set -euo pipefail

runs=${1-9}
if [ $# -gt 1 ]; then
  echo "long-run.sh: one argument at most, RUNS (a whole number >= 9)" >&2
  exit 2
fi
# Six digits at most, so bash's 64-bit arithmetic cannot wrap; base 10 so that 010 is not octal.
if ! [[ $runs =~ ^[0-9]{1,6}$ ]] || ((10#$runs < 9)); then
  echo "long-run.sh: RUNS \`$runs\`: allowed is a whole number >= 9 (a median of fewer says little)" >&2
  exit 2
fi
runs=$((10#$runs))
if ! [ -f halfcar-bench/reference/long_run.c ]; then
  echo "long-run.sh: run from the workspace root (no halfcar-bench/reference/long_run.c here)" >&2
  exit 2
fi

tmp=$(mktemp -d)
trap 'rm -rf -- "$tmp"' EXIT
# Without these an interrupt would end bash without running the EXIT trap's cleanup.
trap 'exit 130' INT
trap 'exit 143' TERM

cli=target/release/halfcar
long=(simulate --vehicle 8x8 --speed 40 --t-end 1000 --dt 1e-4 --method rk4 --format summary)
check=(simulate --vehicle 8x8 --speed 40 --t-end 10 --dt 1e-4 --method rk4 --format json)
c_prog=$tmp/long_run_c

echo "long-run.sh: \`$cli ${long[*]}\` against halfcar-bench/reference/long_run.c (cc -O2 -std=c99), $runs runs each, alternating, wall time"
cargo build --release -p halfcar-cli --locked
# Plain -O2 for the default target: the same baseline x86-64 as the Rust release build, no -march.
cc -O2 -std=c99 -o "$c_prog" halfcar-bench/reference/long_run.c -lm
echo "cc: $(cc --version | head -n 1)"

# The same run, or the timing compares nothing: max and RMS of bounce and pitch at t-end 10
# (10^5 steps), from the JSON's metrics (the summary table has 6 digits, too few for 1e-6).
"$cli" "${check[@]}" -o "$tmp/check.json"
cli_fig=$(awk '
  /^  "metrics": \[/ { inside = 1; next }
  inside && /^  \]/ { exit }
  inside && /"(max|rms|name)":/ {
    key = $1; gsub(/[":]/, "", key); val = $2; gsub(/[",]/, "", val); f[key] = val
  }
  inside && /^    }/ {
    if (f["name"] == "bounce" || f["name"] == "pitch") print f["name"], f["max"], f["rms"]
    delete f
  }
' "$tmp/check.json")
rm -- "$tmp/check.json"
c_fig=$("$c_prog" 10 | awk '$1 == "bounce" || $1 == "pitch" { print $1, $2, $4 }')
# The CLI refines a peak between samples by a cubic Hermite, so its max may exceed the sampled max
# the C program keeps (by 1.5e-9 relative for the bounce here); 1e-6 allows that. It is still
# tight enough to notice the road met a fraction of a step off: asking the road at each stage's
# time, so that the step ending on a jump sees it in its last stage, moves the bounce RMS by
# 9.5e-7. Both RMS are over the samples t = k dt, k = 0..10^5.
awk -v cli="$cli_fig" -v c="$c_fig" -v out="$tmp/differ" '
  function rel(x, y) { if (y == 0) return x == 0 ? 0 : 1; return (x > y ? x - y : y - x) / (y < 0 ? -y : y) }
  function load(text, into,   n, rows, i, w) {
    n = split(text, rows, "\n")
    for (i = 1; i <= n; i++) if (split(rows[i], w, " ") == 3) { into[w[1] " max"] = w[2]; into[w[1] " rms"] = w[3] }
  }
  BEGIN {
    load(cli, l); load(c, r); printf "" > out
    split("bounce max,bounce rms,pitch max,pitch rms", names, ",")
    for (i = 1; i <= 4; i++) {
      k = names[i]
      if (!(k in l) || !(k in r)) { printf "%s (missing: CLI `%s`, C `%s`) ", k, l[k], r[k] > out; continue }
      d = rel(r[k] + 0, l[k] + 0)
      printf "check, t-end 10: %s C %.17g CLI %.17g, relative difference %.2g\n", k, r[k], l[k], d
      if (!(d <= 1e-6)) printf "%s (%.2g) ", k, d > out
    }
  }'
differ=$(cat "$tmp/differ")
if [ -n "$differ" ]; then
  echo "long-run.sh: the C program and the CLI do not run the same model; beyond 1e-6 relative: ${differ% }; no timing" >&2
  exit 1
fi
# Wall seconds of one run, its output discarded; a failed run stops the script (errexit does not
# reach inside the command substitution this is called in).
wall() {
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null || { echo "long-run.sh: \`$*\` failed" >&2; return 1; }
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.6f\n", b - a }'
}

echo "load at start: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-5s %8s %8s %8s\n' pair "C (s)" "CLI (s)" CLI/C
: >"$tmp/pairs"
for ((i = 1; i <= runs; i++)); do
  tc=$(wall "$c_prog" 1000)
  tr=$(wall "$cli" "${long[@]}")
  echo "$tc $tr" >>"$tmp/pairs"
  awk -v i="$i" -v c="$tc" -v r="$tr" 'BEGIN { printf "%-5d %8.3f %8.3f %8.3f\n", i, c, r, r / c }'
done
echo "load at end: $(cut -d' ' -f1-3 /proc/loadavg)"

# Median (the mean of the middle two for an even count), min and max of a column of numbers.
stats() { sort -g | awk '{ v[NR] = $1 } END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; print m, v[1], v[NR] }'; }
read -r mc lc hc < <(awk '{ print $1 }' "$tmp/pairs" | stats)
read -r mr lr hr < <(awk '{ print $2 }' "$tmp/pairs" | stats)
read -r mq lq hq < <(awk '{ print $2 / $1 }' "$tmp/pairs" | stats)
awk -v mc="$mc" -v lc="$lc" -v hc="$hc" -v mr="$mr" -v lr="$lr" -v hr="$hr" \
  -v mq="$mq" -v lq="$lq" -v hq="$hq" 'BEGIN {
  printf "median C   %.3f s (spread %.3f-%.3f)\n", mc, lc, hc
  printf "median CLI %.3f s (spread %.3f-%.3f)\n", mr, lr, hr
  printf "CLI / C: ratio of the medians %.3f; median of the pair ratios %.3f (spread %.3f-%.3f)\n", mr / mc, mq, lq, hq
}'
