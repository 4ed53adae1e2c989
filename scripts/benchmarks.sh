#!/usr/bin/env bash
# Measures everything BENCHMARKS.md reports and rewrites it (issue 7):
# criterion benches (policies, cargo, rendezvous), the core timings natively
# and in headless Chromium, the browser test's frame budget (as Chromium
# runs it, and with all wasm optimised from the start), Table 3's wall
# time, then
# `node scripts/benchmarks.mjs`. Takes about 20 minutes on 2 cores; run
# it on a quiet machine.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "$#" -gt 0 ]; then
    echo "benchmarks.sh: takes no options, got $*" >&2
    exit 2
fi
source .ci/tools.sh
need_web_tools
need_test_tools

mkdir -p target/bench
load() { cut -d' ' -f1-3 /proc/loadavg; }
load_before="$(load)"

cargo bench --no-default-features --bench policies --bench cargo --bench rendezvous
cargo bench --no-default-features --bench wasm_native
trunk build --release
node tests/browser/bench.mjs dist
node tests/browser/run.mjs dist
cp target/browser/frame_logic.json target/bench/frame_logic.json
# The frame budget again with all of the lab's wasm optimised from the start
# (no V8 baseline tier, nothing tiers up while the lab runs).
CAFVI_JS_FLAGS="--no-wasm-dynamic-tiering --no-wasm-lazy-compilation" node tests/browser/run.mjs dist
cp target/browser/frame_logic.json target/bench/frame_logic_optimised.json

cargo build --release --no-default-features --bin cafvi
# wall_s OUT CMD...: runs CMD (stdout to the file OUT) and prints its wall time in s.
wall_s() {
    local start end out="$1"
    shift
    start=$(date +%s.%N)
    "$@" >"$out"
    end=$(date +%s.%N)
    awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f\n", b - a }' 
}
axial_cmd="cafvi table3 --trials 100 --seed 0 --policies manhattan,axial-sum,convex-sum --json"
# Three runs, as this machine's speed wanders by 10 % from run to run; the median is judged.
axial_runs=()
for _ in 1 2 3; do axial_runs+=("$(wall_s /dev/null target/release/$axial_cmd)"); done
axial_s=$(printf '%s\n' "${axial_runs[@]}" | sort -g | sed -n 2p)
axial_list=$(IFS=,; echo "${axial_runs[*]}")
# Table 3 with the baselines: once (about 4 minutes); its rows and times are
# kept for REPRODUCTION.md.
all_cmd="cafvi table3 --trials 100 --seed 0 --policies manhattan,axial-sum,convex-sum,discrete,hoot --json"
all_s=$(wall_s target/bench/table3_all.json target/release/$all_cmd)

cat > target/bench/run.json <<JSON
{"cpus":$(nproc),"cpu_model":"$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)",
 "rustc":"$(rustc --version)","date":"$(date -u +%Y-%m-%d)",
 "load_before":"$load_before","load_after":"$(load)",
 "frame_logic":$(cat target/bench/frame_logic.json),
 "frame_logic_optimised":$(cat target/bench/frame_logic_optimised.json),
 "table3_axial_s":$axial_s,"table3_axial_runs_s":[$axial_list],"table3_axial_command":"$axial_cmd",
 "table3_all_s":$all_s,"table3_all_command":"$all_cmd"}
JSON
node scripts/benchmarks.mjs
