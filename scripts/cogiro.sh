#!/usr/bin/env bash
# The main job, on a fresh machine: set-up (Debian packages, Python venv, both
# FMUs), then the paper's pick-and-place task in closed loop through the Rust
# co-simulation master and the two FMUs, Case A and Case B, with a summary
# printed per run, the CSV and summaries in results/, and figures like the
# paper's Figs. 3-10 (plus 3D pictures and an animation) in results/figures/.
#
# Usage: scripts/cogiro.sh [case-a|case-b ...]   (default: both)
#        PRESET=paper scripts/cogiro.sh          (default: tuned)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
scripts/setup.sh
preset=${PRESET:-tuned}
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(case-a case-b)
cargo build -q --release -p cogiro-cosim --bin cosim
for case in "${cases[@]}"; do
  echo "== $case, $preset gains"
  target/release/cosim "$case" --preset "$preset" --out results
  .venv/bin/python scripts/plot_results.py "results/$case-$preset.csv" --out "results/figures/$case-$preset"
done
echo "results in $here/results (CSV, summaries) and $here/results/figures (PNG, GIF)"
