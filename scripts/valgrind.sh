#!/usr/bin/env bash
# Memory check of both FMUs under valgrind memcheck: the driver
# fmu/robustness/examples/valgrind_loop.rs runs, through the fmi importer and
# the real shared libraries of build/fmus, a closed loop of [seconds] at 1 ms
# (default 2 s) with an FMU state saved, serialized, deserialized and
# restored, FMU state get / set / serialize / deserialize / free cycles and
# instantiate / reset / free cycles on each FMU. Fails on any memcheck
# error, on definitely or indirectly lost bytes, or when the driver fails.
# Prints the summary.
# Usage: scripts/valgrind.sh [--bin PATH] [seconds]
#   --bin PATH: use an already built driver (the Rust test does: no nested cargo).
# Without valgrind it exits 2 (a skip), or 1 under CI (CI=true).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"

bin=""
if [ "${1:-}" = "--bin" ]; then
  bin=$2
  shift 2
fi
seconds=${1:-2}

if ! command -v valgrind >/dev/null 2>&1; then
  if [ "${CI:-}" = "true" ]; then
    echo "valgrind.sh: FAILED: valgrind is not installed, and CI=true needs it: run scripts/setup.sh (it installs valgrind)" >&2
    exit 1
  fi
  echo "valgrind.sh: valgrind is not installed (scripts/setup.sh installs it)" >&2
  exit 2
fi
fmus=${COGIRO_FMU_DIR:-$here/build/fmus}
if [ -z "$bin" ]; then
  # Build the FMUs of fmu/fmus.txt if one is missing.
  for id in $(sed 's/#.*//' "$here/fmu/fmus.txt"); do
    if [ ! -f "$fmus/$id.fmu" ]; then
      cargo run -q --release -p fmu-packager -- --out "$fmus" --all
      break
    fi
  done
  cargo build -q --release -p fmu-robustness --example valgrind_loop
  bin=${CARGO_TARGET_DIR:-$here/target}/release/examples/valgrind_loop
fi

log=$(mktemp)
trap 'rm -f "$log"' EXIT
start=$(date +%s)
status=0
valgrind --leak-check=full --show-leak-kinds=definite,indirect --error-exitcode=1 \
  --errors-for-leak-kinds=definite,indirect --log-file="$log" "$bin" "$seconds" || status=$?
elapsed=$(( $(date +%s) - start ))

errors=$(sed -n 's/.*ERROR SUMMARY: \([0-9,]*\) errors.*/\1/p' "$log" | tail -1 | tr -d ,)
definite=$(sed -n 's/.*definitely lost: \([0-9,]*\) bytes.*/\1/p' "$log" | tail -1 | tr -d ,)
indirect=$(sed -n 's/.*indirectly lost: \([0-9,]*\) bytes.*/\1/p' "$log" | tail -1 | tr -d ,)
# No "lost" lines: valgrind found no leak at all ("All heap blocks were freed").
definite=${definite:-0}
indirect=${indirect:-0}
echo "valgrind.sh: ${seconds} s closed loop at 1 ms, FMU state and instantiate/free cycles under memcheck in ${elapsed} s"
grep -E "in use at exit|total heap usage|definitely lost|indirectly lost|possibly lost|still reachable|All heap blocks|ERROR SUMMARY" "$log" | sed 's/^==[0-9]*== */  /'
if [ -z "$errors" ]; then
  echo "valgrind.sh: FAILED: no ERROR SUMMARY in the valgrind log:" >&2
  cat "$log" >&2
  exit 1
fi
if [ "$status" -ne 0 ] || [ "$errors" -ne 0 ] || [ "$definite" -ne 0 ] || [ "$indirect" -ne 0 ]; then
  echo "valgrind.sh: FAILED: exit $status, $errors errors, $definite bytes definitely lost, $indirect bytes indirectly lost" >&2
  cat "$log" >&2
  exit 1
fi
echo "valgrind.sh: OK: 0 errors, 0 bytes definitely lost, 0 bytes indirectly lost"
