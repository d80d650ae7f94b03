#!/usr/bin/env bash
# `selm check` every scene in a directory; each must be accepted (exit 0).
#
#   check_good_scenes.sh SELM_BINARY SCENE_DIR
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: $0 SELM_BINARY SCENE_DIR" >&2
  exit 2
fi
selm=$1
dir=$2

shopt -s nullglob
scenes=("$dir"/*.yaml)
shopt -u nullglob
if [[ ${#scenes[@]} -eq 0 ]]; then
  echo "FAIL: no scenes in $dir"
  exit 1
fi

failed=()
for scene in "${scenes[@]}"; do
  code=0
  msg=$("$selm" check "$scene" 2>&1) || code=$?
  if [[ $code -eq 0 ]]; then
    echo "ok   $(basename "$scene")"
  else
    echo "FAIL $(basename "$scene") (exit $code): $msg"
    failed+=("$(basename "$scene")")
  fi
done

echo "${#scenes[@]} scenes, ${#failed[@]} failed"
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "failed: ${failed[*]}"
  exit 1
fi
