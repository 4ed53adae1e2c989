# Installs the lab's tools where they are missing; sourced by serve.sh and
# check.sh (never run on its own). Versions follow ../shared/SETUP.md:
#   wasm32-unknown-unknown target   rustup
#   trunk 0.21.14                   cargo install --locked (0.22 needs rustc 1.96)
#   wasm-bindgen-cli = Cargo.lock   cargo install, without --locked
#   wasm-opt 132                    npm's binaryen (Debian's 108 breaks the wasm)
#   Debian packages                 apt-get, as root (or through sudo)

TRUNK_VERSION="0.21.14"
BINARYEN_VERSION="132.0.0"

# Runs a command as root: directly when we are root, else through sudo.
as_root() {
    if [ "$(id -u)" -eq 0 ]; then
        "$@"
    else
        sudo "$@"
    fi
}

# need_apt PKG...: installs the Debian packages that are not installed.
need_apt() {
    local missing=()
    local pkg
    for pkg in "$@"; do
        dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "ok installed" || missing+=("$pkg")
    done
    if [ "${#missing[@]}" -gt 0 ]; then
        echo "installing Debian packages: ${missing[*]}"
        as_root apt-get update -q
        as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
    fi
}

# The wasm-bindgen version locked in Cargo.lock.
locked_wasm_bindgen_version() {
    awk '/^name = "wasm-bindgen"$/ { found = 1; next } found && /^version = / { gsub(/"/, "", $3); print $3; exit }' Cargo.lock
}

need_wasm_target() {
    rustup target list --installed | grep -qx wasm32-unknown-unknown ||
        rustup target add wasm32-unknown-unknown
}

need_trunk() {
    if [ "$(trunk --version 2>/dev/null)" != "trunk $TRUNK_VERSION" ]; then
        echo "installing trunk $TRUNK_VERSION (about 8 minutes on 2 cores)"
        cargo install trunk --version "$TRUNK_VERSION" --locked
    fi
}

need_wasm_bindgen() {
    local version
    version="$(locked_wasm_bindgen_version)"
    if [ -z "$version" ]; then
        echo "no wasm-bindgen in Cargo.lock" >&2
        return 1
    fi
    if [ "$(wasm-bindgen --version 2>/dev/null)" != "wasm-bindgen $version" ]; then
        echo "installing wasm-bindgen-cli $version (about 5 minutes on 2 cores)"
        # Without --locked: its locked webpki-roots is not in the registry.
        cargo install wasm-bindgen-cli --version "$version" --force
    fi
}

need_node() {
    command -v node >/dev/null && command -v npm >/dev/null || need_apt nodejs npm
}

need_wasm_opt() {
    if ! wasm-opt --version 2>/dev/null | grep -q "version ${BINARYEN_VERSION%%.*}"; then
        need_node
        echo "installing wasm-opt (npm binaryen@$BINARYEN_VERSION)"
        as_root npm install -g "binaryen@$BINARYEN_VERSION"
    fi
}

# Everything the web build needs: serve.sh and check.sh.
need_web_tools() {
    need_wasm_target
    need_trunk
    need_wasm_bindgen
    need_wasm_opt
}

# What the tests need beyond the web build: check.sh.
need_test_tools() {
    # Mesa's lavapipe (software Vulkan) renders egui_kittest's wgpu snapshots.
    need_apt chromium mesa-vulkan-drivers libvulkan1 libegl1 libgl1-mesa-dri fonts-dejavu-core
    need_node
    if [ ! -d tests/browser/node_modules ] ||
        [ tests/browser/package-lock.json -nt tests/browser/node_modules/.package-lock.json ]; then
        (cd tests/browser && npm ci --no-audit --no-fund)
    fi
}
