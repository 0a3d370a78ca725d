#!/usr/bin/env bash
# Every timing the README's Performance section quotes, in one sweep on one machine, each with
# the time and the load it ran at: `halfcar-bench/measure-all.sh [OUT_DIR]` from the workspace
# root (default OUT_DIR: target/measure-all), into a new file `timings-<date>-<time>.txt` there
# (never over one that exists). Run it on a quiet machine: everything is built first, then
# timed; the timings take about 15 minutes on 2 cores (the first build of the native benches
# and of the compile probe's dependencies as long again). The native (AVX2) tables are built
# with `-C target-cpu=native` into target/native, the expansion probe into target/expand-probe.
set -euo pipefail
out=${1:-target/measure-all}
mkdir -p "$out"
log="$out/timings-$(date +%Y%m%d-%H%M%S).txt"
if [ -e "$log" ] || [ -L "$log" ]; then
  echo "measure-all.sh: $log exists; not writing over it" >&2
  exit 2
fi
# Absolute: criterion runs a bench from its package's folder and writes under the target dir.
native=(env RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR="$PWD/target/native")
cargo build --release -p halfcar-cli --locked
cargo bench -p halfcar-bench --locked --no-run
"${native[@]}" cargo bench -p halfcar-bench --locked --bench rk4 --bench batch --no-run
(cd halfcar-bench/compile-probe && cargo build --release --quiet && cargo build --release --quiet --features ten)
h=target/release/halfcar
stamp() { echo "== $* $(date +%H:%M:%S) load $(cut -d' ' -f1-3 /proc/loadavg)"; }
timed() { /usr/bin/time -f "%e s wall %U s user" "$@" > /dev/null; }
bench() { stamp "$1"; cargo bench -q -p halfcar-bench --locked --bench "$1" -- --noplot 2>&1 | grep -E 'time:|^[a-z]'; }
native_bench() { stamp "$1, native"; "${native[@]}" cargo bench -q -p halfcar-bench --locked --bench "$1" -- --noplot 2>&1 | grep -E 'time:|^[a-z]'; }
{
  bench long_run
  bench long_run
  stamp "the long run against C, alternating"
  halfcar-bench/long-run.sh 11
  stamp "CLI long run"
  for _ in 1 2 3 4 5; do
    timed $h simulate --vehicle 8x8 --speed 40 --t-end 1000 --dt 1e-4 --method rk4 --format summary
  done
  bench rk4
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
