#!/bin/sh
# Release compile time of a user's crate with 1 and with 10 `halfcar!` layouts, each calling
# `simulate` with a method chosen at run time (so every integrator is compiled for every model).
# Dependencies are built first and not counted; each figure is the median of 3 rebuilds of the
# crate alone (`touch src/main.rs`). Usage: halfcar-bench/compile-probe/measure.sh
set -eu
cd "$(dirname "$0")"
cargo build --release --quiet
cargo build --release --quiet --features ten
time_one() {
    for _ in 1 2 3; do
        touch src/main.rs
        /usr/bin/time -f "%e %U" cargo build --release --quiet "$@" 2>&1 | tail -1
    done | sort -n | sed -n 2p
}
one=$(time_one)
ten=$(time_one --features ten)
echo "layouts  wall_s  user_s"
echo "1        $one" | awk '{print $1"        "$2"    "$3}'
echo "10       $ten" | awk '{print $1"       "$2"    "$3}'
echo "$one $ten" | awk '{printf "per extra layout: %.2f s wall, %.2f s user\n", ($3-$1)/9, ($4-$2)/9}'
