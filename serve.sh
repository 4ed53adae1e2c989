#!/usr/bin/env bash
# Builds the web lab (release, offline) and serves it at http://127.0.0.1:8080,
# installing the tools it needs where they are missing. Ctrl-C stops it.
set -euo pipefail
cd "$(dirname "$0")"
source .ci/tools.sh

need_web_tools
echo
echo "cafvi-lab: building, then serving at http://127.0.0.1:8080 (rebuilds on change; Ctrl-C stops)"
echo
exec trunk serve --release --address 127.0.0.1 --port 8080
