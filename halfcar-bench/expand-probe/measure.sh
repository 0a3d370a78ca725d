#!/usr/bin/env bash
# The table of compile time against layout size in docs/performance.md ("Compile cost per
# layout and expansion"): for N = 2 to 64 axles, a probe crate holding one `halfcar!` layout
# and a function calling its `derivative`, timed by rustc's own `-Z time-passes` (wall seconds
# of one build, so the load of the machine shows in them: the header prints it) and expanded by
# `-Zunpretty=expanded`.
# Dev profile of the probe's own workspace, as a user's crate would have.
# Usage: halfcar-bench/expand-probe/measure.sh
set -euo pipefail
# rustc prints `0.040` whatever the locale; bash's printf and awk would read and write commas.
export LC_ALL=C

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
# One target dir for every N, so that halfcar-core and its dependencies are compiled once.
export CARGO_TARGET_DIR="$root/target/expand-probe"
# Set for every cargo call, the untimed one too: proc-macro2's and thiserror's build scripts
# rerun when RUSTC_BOOTSTRAP changes, which would put a rebuild of the dependencies into the
# first timed run.
export RUSTC_BOOTSTRAP=1

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

crate="$work/expand-probe"
mkdir -p "$crate/src"
cat >"$crate/Cargo.toml" <<TOML
[package]
name = "expand-probe"
version = "0.0.0"
edition = "2024"
publish = false

[dependencies]
halfcar-core = { path = "$root/halfcar-core" }

[workspace]
TOML
# The workspace's lock, so that the probe compiles the dependency versions the project does
# (and needs no registry for them); cargo drops the entries it does not use.
cp "$root/Cargo.lock" "$crate/Cargo.lock"

# Writes src/lib.rs for a layout of $1 axles evenly spaced from +3 to -3 m.
write_lib() {
    local n=$1 axles
    axles=$(awk -v n="$n" 'BEGIN {
        for (i = 0; i < n; i++) printf "%s%.6g", (i ? ", " : ""), 3 - 6 * i / (n - 1)
    }')
    cat >"$crate/src/lib.rs" <<RUST
//! Written by halfcar-bench/expand-probe/measure.sh: one $n-axle layout.

use halfcar_core::{Model, halfcar};

halfcar! {
    /// $n axles, evenly spaced from 3 m ahead of the centre of gravity to 3 m behind it.
    pub struct Probe { axles: [$axles] }
}

/// A caller of the generated \`derivative\`: a library's non-generic public function is
/// compiled, and with it the generic code it instantiates.
pub fn probe_derivative(
    car: &Probe,
    x: &<Probe as Model>::State,
    road: &<Probe as Model>::Wheels<f64>,
    dx: &mut <Probe as Model>::State,
) {
    car.derivative(x, road, dx);
}
RUST
}

# Runs cargo in the probe; on failure shows what it said, which the caller had redirected.
probe_cargo() {
    local out=$1
    shift
    if ! (cd "$crate" && cargo "$@") >"$out" 2>"$work/stderr"; then
        cat "$work/stderr" >&2
        echo "measure.sh: cargo $* failed" >&2
        exit 1
    fi
}

# The seconds of pass $1 in the -Z time-passes output $2 (lines `time: 0.040; rss: ...<TAB>name`).
pass_time() {
    local found
    found=$(sed -n "s/^time: *\([0-9.]*\);.*\t$1\$/\1/p" "$2")
    if [ "$(printf '%s\n' "$found" | grep -c .)" -ne 1 ]; then
        echo "measure.sh: expected one '$1' line in rustc's -Z time-passes output; its passes:" >&2
        sed -n 's/^time:.*\t//p' "$2" | tr '\n' ' ' >&2
        echo >&2
        exit 1
    fi
    printf '%s' "$found"
}

# 51532 -> "51 532", the grouping of docs/performance.md.
group() {
    printf '%s' "$1" | sed ':a;s/\B[0-9]\{3\}\>/ &/;ta'
}

echo "halfcar expand probe: one N-axle halfcar! layout and a caller of its derivative,"
echo "  timed: RUSTC_BOOTSTRAP=1 cargo rustc --lib -- -Z time-passes (dev profile, one run each)"
echo "  sized: RUSTC_BOOTSTRAP=1 cargo rustc --lib -- -Zunpretty=expanded | wc -c / wc -l"
echo "rustc: $(cd "$crate" && "${RUSTC:-rustc}" --version)"
echo "target dir: $CARGO_TARGET_DIR"
echo "start: $(date '+%Y-%m-%d %H:%M:%S %Z'), loadavg $(cat /proc/loadavg)"

start=$SECONDS
write_lib 2
echo "building the dependencies (not timed) ..." >&2
probe_cargo /dev/null build --quiet --lib
echo "dependencies built in $((SECONDS - start)) s"
echo

start=$SECONDS
echo "| N | expand_crate (s) | rustc total (s) | expanded crate (bytes / lines) |"
echo "|---|---|---|---|"
for n in 2 4 8 16 32 64; do
    write_lib "$n"
    # Every timed build compiles from scratch: an incremental session left by the untimed
    # build or an earlier run of this script would let rustc reuse its work.
    rm -rf "$CARGO_TARGET_DIR"/debug/incremental/expand_probe-*
    touch "$crate/src/lib.rs"
    probe_cargo "$work/passes.out" rustc --quiet --lib -- -Z time-passes
    cp "$work/stderr" "$work/passes"
    expand=$(pass_time expand_crate "$work/passes")
    total=$(pass_time total "$work/passes")

    touch "$crate/src/lib.rs"
    probe_cargo "$work/expanded.rs" rustc --quiet --lib -- -Zunpretty=expanded
    bytes=$(wc -c <"$work/expanded.rs")
    lines=$(wc -l <"$work/expanded.rs")

    printf '| %s | %.3f | %.2f | %s / %s |\n' \
        "$n" "$expand" "$total" "$(group "$bytes")" "$(group "$lines")"
done
echo
echo "timed part: $((SECONDS - start)) s"
echo "end: $(date '+%Y-%m-%d %H:%M:%S %Z'), loadavg $(cat /proc/loadavg)"
