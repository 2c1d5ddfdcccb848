#!/usr/bin/env bash
# Mutation testing of the core crate `cogiro` with cargo-mutants (not in CI).
#
# By default it mutates the functions that carry the physics and the control
# law (the `examine_re` list of .cargo/mutants.toml) and runs the core's own
# tests that pin them (its `additional_cargo_test_args`) with nextest, built
# with the fast `mutants` profile of Cargo.toml. Each mutant is one
# incremental rebuild of the core and its test binaries; a mutant whose tests
# run past 3x the baseline test time (at least 60 s) counts as a timeout.
# Results and logs go to build/mutants/NAME/mutants.out (outcomes.json,
# caught.txt, missed.txt, timeout.txt, unviable.txt); docs/mutants.md is the
# committed report.
#
# Usage: scripts/mutants.sh [OPTIONS] [-- CARGO_MUTANTS_ARGS...]
#   --name NAME      output directory build/mutants/NAME (default: physics)
#   --all            every function of the core, not only the physics set
#                    (about 2 600 mutants: shard it)
#   --in-diff FILE   only the mutants in code a unified diff touches
#   --since REV      only the mutants in code changed since git REV
#                    (git diff REV, written to build/mutants/NAME.diff)
#   --shard K/N      run shard K of N (0-based K), e.g. 0/4 ... 3/4 on four
#                    machines or days; the shards together are the whole run
#   --list           list the mutants that would run, build nothing
#   -h, --help       this text
# Anything after `--` goes to cargo mutants (e.g. `-- --jobs 2`, `-- -F winch`).
# Exit status that of cargo mutants: 0 all caught, 2 some missed, 3 some
# timed out, 4 the unmutated tree failed its tests.
# Needs cargo-mutants (`cargo install cargo-mutants`) and cargo-nextest.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"

usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; }

name=physics
args=()
diff_file=
since=
list=0
while [ $# -gt 0 ]; do
  case "$1" in
    --name) name=$2; shift 2 ;;
    --all) args+=(-f 'src/**/*.rs' -F '.'); shift ;;
    --in-diff) diff_file=$2; shift 2 ;;
    --since) since=$2; shift 2 ;;
    --shard) args+=(--shard "$2"); shift 2 ;;
    --list) list=1; shift ;;
    -h | --help) usage; exit 0 ;;
    --) shift; args+=("$@"); break ;;
    *) echo "mutants.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done

for tool in cargo-mutants cargo-nextest; do
  if ! command -v "$tool" >/dev/null; then
    echo "mutants.sh: $tool not found: cargo install ${tool#cargo-}" >&2
    exit 1
  fi
done

out=build/mutants/$name
mkdir -p "$out"
if [ -n "$since" ]; then
  diff_file=$out.diff
  git diff "$since" -- src >"$diff_file"
fi
if [ -n "$diff_file" ]; then
  args+=(--in-diff "$diff_file")
fi

if [ "$list" = 1 ]; then
  exec cargo mutants -p cogiro --list "${args[@]}"
fi
start=$(date +%s)
status=0
cargo mutants -p cogiro --output "$out" "${args[@]}" || status=$?
end=$(date +%s)
echo "mutants.sh: $(( (end - start) / 60 )) min $(( (end - start) % 60 )) s on $(nproc) cores," \
  "$(date -u +%Y-%m-%d); results in $out/mutants.out"
# cargo mutants' status: 0 all caught, 2 some missed, 3 some timed out, 4 the
# unmutated tree failed its tests.
exit "$status"
