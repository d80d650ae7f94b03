# Sourced by the trust scripts after they have read their arguments: strict mode, a
# scratch directory that becomes the working directory and is removed on exit, and
# fail MESSAGE (prints FAIL: MESSAGE, exits 1).
set -euo pipefail
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
