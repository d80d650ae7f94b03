#!/usr/bin/env bash
# Run every malformed scene in a directory through `selm run` and check that it is
# rejected before any work: exit code 2, the message "FILE:LINE: key.path:" on stderr
# as the scene's header promises, and no output file (nor its .part) left behind.
#
#   run_bad_scenes.sh SELM_BINARY SCENE_DIR
#
# Each scene starts with
#   # expect: LINE KEY.PATH        (KEY.PATH "-" for messages about the whole file,
#                                  which read "FILE:LINE: reason")
#   # expect-text: SUBSTRING       (optional; must also appear on stderr)
#   # expect-in: FILE              (optional; the error is in this structure file, as
#                                  the scene names it, not in the scene)
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: $0 SELM_BINARY SCENE_DIR" >&2
  exit 2
fi
selm=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
dir=$(cd "$2" && pwd)
min_scenes=25

[[ -x "$selm" ]] || { echo "not executable: $selm" >&2; exit 2; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

shopt -s nullglob
scenes=("$dir"/*.yaml)
shopt -u nullglob

failed=()
for scene in "${scenes[@]}"; do
  name=$(basename "$scene")
  header=$(sed -n '1s/^\xEF\xBB\xBF//;1p' "$scene") # a byte order mark is not the header's
  if [[ ! "$header" =~ ^#\ expect:\ ([0-9]+)\ ([^[:space:]]+)[[:space:]]*$ ]]; then
    echo "FAIL $name: first line is not '# expect: LINE KEY.PATH'"
    failed+=("$name")
    continue
  fi
  line=${BASH_REMATCH[1]}
  key=${BASH_REMATCH[2]}
  text=$(sed -n 's/^# expect-text: //p' "$scene" | head -n 1)
  where=$(sed -n 's/^# expect-in: //p' "$scene" | head -n 1) # a structure file's error
  where=${where:-$scene}
  if [[ "$key" == "-" ]]; then
    want="$where:$line: "
  else
    want="$where:$line: $key: "
  fi

  work="$tmp/$name.d"
  mkdir "$work"
  out="$work/out.h5"
  code=0
  (cd "$work" && "$selm" run "$scene" -o "$out" -q) >"$work/stdout" 2>"$work/stderr" ||
    code=$?
  err=$(cat "$work/stderr")

  problems=()
  [[ $code -eq 2 ]] || problems+=("exit code $code, expected 2")
  [[ "$err" == *"$want"* ]] || problems+=("stderr lacks '$want'")
  if [[ -n "$text" && "$err" != *"$text"* ]]; then
    problems+=("stderr lacks '$text'")
  fi
  [[ ! -e "$out" ]] || problems+=("out.h5 was created")
  [[ ! -e "$out.part" ]] || problems+=("out.h5.part was created")
  leftover=$(find "$work" -mindepth 1 -not -name stdout -not -name stderr -not -name out.h5 \
    -not -name out.h5.part | head -n 1)
  [[ -z "$leftover" ]] || problems+=("created $(basename "$leftover")")

  if [[ ${#problems[@]} -eq 0 ]]; then
    echo "ok   $name: ${err#selm: }"
  else
    failed+=("$name")
    echo "FAIL $name:"
    for p in "${problems[@]}"; do echo "       $p"; done
    echo "       stderr: $err"
  fi
done

echo "${#scenes[@]} scenes, ${#failed[@]} failed"
status=0
if [[ ${#scenes[@]} -lt $min_scenes ]]; then
  echo "FAIL: only ${#scenes[@]} scenes in $dir (at least $min_scenes expected)"
  status=1
fi
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "failed: ${failed[*]}"
  status=1
fi
exit $status
