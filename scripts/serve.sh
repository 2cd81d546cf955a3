#!/usr/bin/env bash
# Serves the page at http://127.0.0.1:8080/ and rebuilds it on change. Installs what is
# missing first (scripts/tools.sh). Extra arguments go to `trunk serve` (e.g. --release).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# shellcheck source=scripts/tools.sh
source scripts/tools.sh
ensure_build_tools
exec trunk serve "$@"
