#!/usr/bin/env bash
# Everything CI checks, in order; stops at the first failure. Installs the
# tools it needs where they are missing (see .ci/tools.sh). Each step is
# printed with its duration; a summary follows at the end.
set -euo pipefail
cd "$(dirname "$0")"
source .ci/tools.sh

STEPS=()
START_ALL=$SECONDS

# step NAME CMD...: runs CMD, printing NAME and how long it took.
step() {
    local name="$1"
    shift
    echo
    echo "==> $name"
    echo "    \$ $*"
    local start=$SECONDS
    "$@"
    local took=$((SECONDS - start))
    STEPS+=("$(printf '%5ds  %s' "$took" "$name")")
    echo "<== $name: ${took}s"
}

# The build's size, beside what is left on its disk: CI once ran out.
disk_report() {
    echo "target: $(du -sh target 2>/dev/null | cut -f1), $(df -h --output=avail . | tail -1 | tr -d ' ') left on its disk"
}

# A failed step ends the run through `set -e`; say which one.
on_exit() {
    local status=$?
    if [ "$status" -ne 0 ]; then
        echo
        echo "check.sh: FAILED (exit $status) after $((SECONDS - START_ALL))s"
        disk_report
    fi
}
trap on_exit EXIT

export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"
# winit (through egui_kittest) warns on every test without a runtime dir.
if [ -z "${XDG_RUNTIME_DIR:-}" ]; then
    XDG_RUNTIME_DIR="$(mktemp -d)"
    export XDG_RUNTIME_DIR
fi

step "tools: wasm32 target, trunk, wasm-bindgen, wasm-opt" need_web_tools
step "tools: chromium, lavapipe, node packages" need_test_tools
step "cargo fmt --check" cargo fmt --all -- --check
step "clippy (native, all targets, all features)" \
    cargo clippy --all-targets --all-features -- -D warnings
step "clippy (wasm32: lib and lab)" \
    cargo clippy --target wasm32-unknown-unknown --lib --bin cafvi-lab -- -D warnings
step "cargo test --all-features" cargo test --all-features
step "cargo test --no-default-features (the core, no GUI)" cargo test --no-default-features
step "cargo doc (no warnings)" env RUSTDOCFLAGS="-D warnings" cargo doc --no-deps
step "trunk build --release" trunk build --release
step "browser test (headless Chromium)" node tests/browser/run.mjs dist

echo
echo "check.sh: all steps passed in $((SECONDS - START_ALL))s"
printf '%s\n' "${STEPS[@]}"
disk_report
