#!/usr/bin/env bash
# Times the whole Case B run (trajectory + 2 s at 1 ms, tuned gains) through
# the Rust master and both FMUs (master/benches/case_b.rs, release), then the
# same run through the fmpy master, each with the plant's two solvers
# (solver = 1: Dormand-Prince 5(4), the default; solver = 2: RK3, 1 ms).
# Usage: scripts/bench.sh [RUNS]   (needs build/fmus/*.fmu: scripts/setup.sh)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
runs=${1:-3}
echo "== Rust master (cargo bench -p cogiro-cosim --bench case_b -- $runs)"
cargo bench -q -p cogiro-cosim --bench case_b -- "$runs"
if [ -f scripts/cosim_fmpy.py ] && [ -x .venv/bin/python ]; then
  # Same work as the Rust master's (cosim case-b): Case B, tuned gains, 1 ms,
  # the 16 summary inputs read at every step, the 98 recorded variables every
  # 10th step, in memory, no CSV; for both plant solvers.
  for solver in 1 2; do
    echo "== fmpy master (scripts/cosim_fmpy.py case-b --preset tuned --set plant.solver=$solver, whole run)"
    start=$(date +%s.%N)
    line=$(.venv/bin/python scripts/cosim_fmpy.py case-b --preset tuned -q --set plant.solver=$solver 2>&1 >/dev/null | grep '^simulated')
    end=$(date +%s.%N)
    python3 - "$start" "$end" "$line" "$solver" <<'PY'
import re, sys
start, end, line, solver = float(sys.argv[1]), float(sys.argv[2]), sys.argv[3], sys.argv[4]
sim = float(re.search(r"simulated (\S+) s", line).group(1))
wall = end - start
print(f"fmpy, plant solver {solver}: {sim:.3f} s simulated in {wall:.3f} s wall, process included: "
      f"{sim / wall:.1f}x real time ({line.strip()})")
PY
  done
else
  echo "== fmpy master: scripts/cosim_fmpy.py or .venv missing, only the Rust master was timed"
fi
