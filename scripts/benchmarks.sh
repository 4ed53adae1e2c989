#!/usr/bin/env bash
# Measures everything BENCHMARKS.md reports and rewrites it (issue 7):
# criterion benches (policies, cargo, rendezvous), the core timings natively
# and in headless Chromium, the browser test's frame budget, Table 3's wall
# time, then
# `node scripts/benchmarks.mjs`. Takes about 10-15 minutes on 2 cores; run
# it on a quiet machine. Options:
#   --with-baselines   also time Table 3 with Discrete and HOOT (10 trials;
#                      about an hour on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
source .ci/tools.sh
need_web_tools
need_test_tools

baselines=0
for arg in "$@"; do
    case "$arg" in
        --with-baselines) baselines=1 ;;
        *) echo "benchmarks.sh: unknown option $arg" >&2; exit 2 ;;
    esac
done

mkdir -p target/bench
load() { cut -d' ' -f1-3 /proc/loadavg; }
load_before="$(load)"

cargo bench --no-default-features --bench policies --bench cargo --bench rendezvous
cargo bench --no-default-features --bench wasm_native
trunk build --release
node tests/browser/bench.mjs dist
node tests/browser/run.mjs dist

cargo build --release --no-default-features --bin cafvi
# wall_s CMD...: runs CMD (stdout to /dev/null) and prints its wall time in s.
wall_s() {
    local start end
    start=$(date +%s.%N)
    "$@" >/dev/null
    end=$(date +%s.%N)
    awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f\n", b - a }' 
}
axial_cmd="cafvi table3 --trials 100 --seed 0 --policies manhattan,axial-sum,convex-sum --json"
# Three runs, as this machine's speed wanders by 10 % from run to run; the median is judged.
axial_runs=()
for _ in 1 2 3; do axial_runs+=("$(wall_s target/release/$axial_cmd)"); done
axial_s=$(printf '%s\n' "${axial_runs[@]}" | sort -g | sed -n 2p)
axial_list=$(IFS=,; echo "${axial_runs[*]}")
extra=""
if [ "$baselines" = 1 ]; then
    base_cmd="cafvi table3 --trials 10 --seed 0 --policies discrete,hoot --json"
    base_s=$(wall_s target/release/$base_cmd)
    extra=",\"table3_baselines_s\":$base_s,\"table3_baselines_trials\":10,\"table3_baselines_command\":\"$base_cmd\""
fi

cat > target/bench/run.json <<JSON
{"cpus":$(nproc),"cpu_model":"$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)",
 "rustc":"$(rustc --version)","date":"$(date -u +%Y-%m-%d)",
 "load_before":"$load_before","load_after":"$(load)",
 "frame_logic":$(cat target/browser/frame_logic.json),
 "table3_axial_s":$axial_s,"table3_axial_runs_s":[$axial_list],"table3_axial_command":"$axial_cmd"$extra}
JSON
node scripts/benchmarks.mjs
