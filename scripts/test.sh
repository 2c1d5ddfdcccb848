#!/usr/bin/env bash
# Runs every test of the project on a fresh machine: set-up (Debian packages,
# Python venv, both FMUs), Rust tests of every crate, the Python tests, the
# cross builds. Ends, also after a failure, with how many tests skipped and
# why: the Rust tests' `SKIPPED: <test>: <reason>` lines, pytest's `-rs`
# summary and scripts/cross.sh's `SKIPPED:` line. Under CI (CI=true) a
# missing prerequisite fails its test; the one skip allowed there is the
# CPU dispatch tests' on a CPU without x86-64-v3, and any other skip fails
# the run here.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
logs=$(mktemp -d "${TMPDIR:-/tmp}/cogiro-test.XXXXXX")
allowed="this CPU is not x86-64-v3"

report_skips() {
  local status=$? rust python cross lines
  # A marker may follow other output on its line (a test's name printed first).
  rust=$(cat "$logs"/cargo.txt 2>/dev/null | grep -c 'SKIPPED: ' || true)
  python=$(cat "$logs"/pytest.txt 2>/dev/null |
    sed -n 's/^SKIPPED \[\([0-9]*\)\].*/\1/p' | awk '{n += $1} END {print n + 0}')
  cross=$(cat "$logs"/cross.txt 2>/dev/null | grep -c 'SKIPPED: ' || true)
  lines=$(cat "$logs"/*.txt 2>/dev/null | grep -oE 'SKIPPED(: | \[).*' || true)
  echo "test.sh: $((rust + python + cross)) skipped (Rust $rust, Python $python, cross.sh $cross)"
  if [ -n "$lines" ]; then
    printf '  %s\n' "${lines//$'\n'/$'\n'  }"
    if [ "${CI:-}" = true ] && grep -v "$allowed" <<<"$lines" >/dev/null; then
      echo "test.sh: under CI only \"$allowed\" may skip" >&2
      [ "$status" -ne 0 ] || status=1
    fi
  fi
  rm -rf "$logs"
  exit "$status"
}
trap report_skips EXIT

scripts/setup.sh
cargo test --workspace --release 2>&1 | tee "$logs/cargo.txt"
.venv/bin/python -m pytest -q -rs scripts/tests 2>&1 | tee "$logs/pytest.txt"
scripts/cross.sh 2>&1 | tee "$logs/cross.txt"
