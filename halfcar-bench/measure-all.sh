#!/usr/bin/env bash
# Every timing of docs/performance.md, in one sweep on one machine, each part stamped with the
# time and the load it ran at: `halfcar-bench/measure-all.sh [OUT_DIR]` from the workspace root
# (default OUT_DIR: target/measure-all). The log goes into a new file
# `timings-<date>-<time>.txt` there (never over one that exists), headed by the date, the commit
# measured and the machine, and then into the section "Latest sweep" of docs/performance.md
# (between its `measure-all` markers; the rest of the page is left as it is). That page is the
# only place in the repository with dates, loads and commit ids.
#
# `halfcar-bench/measure-all.sh --doc LOG` writes that section from an existing log and
# measures nothing.
#
# Peak memory (`halfcar-bench/memory.sh`) is measured at the end of the sweep into its own log,
# `memory-<date>-<time>.txt`, and written into the section "Peak memory and run time" (between
# the `memory` markers); `measure-all.sh --memory [OUT_DIR]` measures only that (a minute or two
# after the release build), and `measure-all.sh --memory-doc LOG` writes it from a log.
#
# Run it on a quiet machine: everything is built first, then timed; the timings take about 15
# minutes on 2 cores (the first build of the native benches and of the compile probe's
# dependencies as long again). The native (AVX2) tables are built with `-C target-cpu=native`
# into target/native, the expansion probe into target/expand-probe.
set -euo pipefail
doc=docs/performance.md

# Replaces the lines between the markers of section $2 (default measure-all) of $doc with the
# log $1 in a text block.
write_doc() {
  local log=$1 section=${2-measure-all}
  if ! [ -f "$doc" ]; then
    echo "measure-all.sh: run from the workspace root (no $doc here)" >&2
    exit 2
  fi
  if ! [ -f "$log" ]; then
    echo "measure-all.sh: log \`$log\`: no such file" >&2
    exit 2
  fi
  local begin="<!-- $section: begin -->" end="<!-- $section: end -->"
  if [ "$(grep -c -x -F -e "$begin" -e "$end" "$doc")" != 2 ]; then
    echo "measure-all.sh: $doc must hold one '$begin' and one '$end' line" >&2
    exit 2
  fi
  local tmp
  tmp=$(mktemp "$doc.XXXXXX")
  trap 'rm -f -- "$tmp"' EXIT
  awk -v logfile="$log" -v begin="$begin" -v end="$end" '
    $0 == begin {
      print; print ""; print "```text"
      while ((getline line < logfile) > 0) print line
      print "```"; print ""
      skip = 1; next
    }
    $0 == end { skip = 0 }
    !skip { print }
  ' "$doc" > "$tmp"
  chmod --reference="$doc" "$tmp"
  mv "$tmp" "$doc"
  trap - EXIT
  echo "measure-all.sh: wrote the $section section into $doc"
}

for flag in --doc --memory-doc; do
  if [ "${1-}" = $flag ]; then
    if [ $# -ne 2 ]; then
      echo "measure-all.sh: $flag takes one argument, the log to write into $doc" >&2
      exit 2
    fi
    if [ $flag = --doc ]; then write_doc "$2"; else write_doc "$2" memory; fi
    exit 0
  fi
done
memory_only=
if [ "${1-}" = --memory ]; then
  memory_only=1
  shift
fi
if ! [ -f "$doc" ]; then
  echo "measure-all.sh: run from the workspace root (no $doc here)" >&2
  exit 2
fi
out=${1:-target/measure-all}
mkdir -p "$out"
when=$(date +%Y%m%d-%H%M%S)
log="$out/timings-$when.txt"
memory_log="$out/memory-$when.txt"
for f in "$log" "$memory_log"; do
  if [ -e "$f" ] || [ -L "$f" ]; then
    echo "measure-all.sh: $f exists; not writing over it" >&2
    exit 2
  fi
done
h=target/release/halfcar
# The date, the commit measured and the machine: the head of each log.
machine() {
  local commit cpu memory
  commit=$(git rev-parse --short=12 HEAD)
  git diff --quiet HEAD || commit="$commit with uncommitted changes"
  cpu=$(grep -m1 '^model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
  memory=$(awk '/^MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo)
  echo "== $1 $(date '+%Y-%m-%d %H:%M:%S %Z'), commit $commit"
  echo "== machine: $cpu, $(nproc) cores, $memory; load $(cut -d' ' -f1-3 /proc/loadavg)"
}
# Peak memory into its log and its section of $doc.
memory() {
  { machine memory.sh; halfcar-bench/memory.sh "$h"; } 2>&1 | tee "$memory_log"
  write_doc "$memory_log" memory
}
if [ -n "$memory_only" ]; then
  cargo build --release -p halfcar-cli --locked
  memory
  exit 0
fi
# Absolute: criterion runs a bench from its package's folder and writes under the target dir.
native=(env RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR="$PWD/target/native")
cargo build --release -p halfcar-cli --locked
cargo bench -p halfcar-bench --locked --no-run
"${native[@]}" cargo bench -p halfcar-bench --locked --bench rk4 --bench batch --no-run
(cd halfcar-bench/compile-probe && cargo build --release --quiet && cargo build --release --quiet --features ten)
stamp() { echo "== $* $(date +%H:%M:%S) load $(cut -d' ' -f1-3 /proc/loadavg)"; }
timed() { /usr/bin/time -f "%e s wall %U s user" "$@" > /dev/null; }
bench() { stamp "$1"; cargo bench -q -p halfcar-bench --locked --bench "$1" -- --noplot 2>&1 | grep -E 'time:|^[a-z]'; }
native_bench() { stamp "$1, native"; "${native[@]}" cargo bench -q -p halfcar-bench --locked --bench "$1" -- --noplot 2>&1 | grep -E 'time:|^[a-z]'; }
{
  machine measure-all.sh
  bench long_run
  bench long_run
  stamp "the long run against C, alternating"
  halfcar-bench/long-run.sh 11
  stamp "CLI long run"
  for _ in 1 2 3 4 5; do
    timed $h simulate --vehicle 8x8 --speed 40 --t-end 1000 --dt 1e-4 --method rk4 --format summary
  done
  bench rk4
  bench nonlinear
  bench shock_limit
  bench methods
  stamp "methods, 100 s through the CLI"
  for v in 4x4 6x6 8x8; do for m in rk4 dopri5 exact; do
    echo -n "$v $m: "
    timed $h simulate --vehicle $v --speed 40 --method $m --t-end 100 --dt 1e-4 --format summary
  done; done 2>&1
  bench batch
  bench optimise_rms
  stamp "optimise through the CLI"
  opt=(optimise --vehicle 8x8 --road iso8608:C --speed 60 --format json)
  for _ in 1 2 3 4 5; do timed $h "${opt[@]}" --objective accel_wk_rms --max-travel-rms 0.015; done
  for _ in 1 2 3; do timed $h "${opt[@]}" --front accel_wk_rms,tyre_load_rms --points 21; done
  stamp paper
  paper_out=$(mktemp -d)
  for _ in 1 2 3 4 5; do timed $h paper --out "$paper_out/paper" --force; done
  rm -r "$paper_out"
  native_bench rk4
  native_bench batch
  stamp "compile probe"
  halfcar-bench/compile-probe/measure.sh
  stamp "expansion probe"
  halfcar-bench/expand-probe/measure.sh
  stamp "exact, 10 and 100 s"
  for t in 10 100; do echo -n "t-end $t: "; timed $h simulate --vehicle 8x8 --speed 40 --method exact --t-end $t --format summary; done 2>&1
  stamp done
} 2>&1 | tee "$log"
write_doc "$log"
memory
