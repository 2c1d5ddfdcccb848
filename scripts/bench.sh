#!/usr/bin/env bash
# Times the whole Case B run (trajectory + 2 s at 1 ms, tuned gains) through
# the Rust master and both FMUs (master/benches/case_b.rs, release), then the
# same run through the fmpy master, each with the plant's three solvers
# (solver = 3: Kutta 3(2) with error control, the default; solver = 1:
# Dormand-Prince 5(4); solver = 2: RK3 in fixed 1 ms substeps), at the FMU's
# default tolerance.
# The default FMUs carry a portable binary and an x86-64-v3 build of it,
# which the portable one runs where the CPU has AVX2, FMA, BMI (fmi2-export's
# run-time dispatch): the Rust master is timed with the dispatch on and with
# FMI2_EXPORT_CPU_DISPATCH=0 (the portable code), after checking that the two
# give the same results bit for bit (same Case B CSV and summary from cosim
# case-b). The fmpy master runs with the dispatch on.
# Usage: scripts/bench.sh [RUNS]   (needs build/fmus/*.fmu: scripts/setup.sh)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
runs=${1:-3}

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for dispatch in on off; do
  if [ "$dispatch" = on ]; then
    env=(env -u FMI2_EXPORT_CPU_DISPATCH)
  else
    env=(env FMI2_EXPORT_CPU_DISPATCH=0)
  fi
  # The FMUs say at instantiate (loggingOn) which of their builds runs.
  "${env[@]}" RUST_LOG=info cargo run -q --release -p cogiro-cosim -- case-b --preset tuned --quiet \
    --out "$tmp/$dispatch" >/dev/null 2>"$tmp/$dispatch.log"
  echo "dispatch $dispatch: $(grep -o 'running the [^(]* build' "$tmp/$dispatch.log" | sort -u | paste -sd ';')"
  # The summary without its wall-clock fields.
  grep -v -e wall_time_s -e real_time_factor "$tmp/$dispatch/case-b-tuned-summary.json" >"$tmp/$dispatch.json"
done
if cmp -s "$tmp/on/case-b-tuned.csv" "$tmp/off/case-b-tuned.csv" && cmp -s "$tmp/on.json" "$tmp/off.json"; then
  echo "dispatch on and off: Case B CSV and summary identical"
else
  echo "dispatch on and off: Case B results DIFFER" >&2
  exit 1
fi

echo "== Rust master, default FMUs, dispatch on (cargo bench -p cogiro-cosim --bench case_b -- $runs)"
env -u FMI2_EXPORT_CPU_DISPATCH cargo bench -q -p cogiro-cosim --bench case_b -- "$runs"
echo "== Rust master, default FMUs, FMI2_EXPORT_CPU_DISPATCH=0: the portable code"
FMI2_EXPORT_CPU_DISPATCH=0 cargo bench -q -p cogiro-cosim --bench case_b -- "$runs"
if [ -f scripts/cosim_fmpy.py ] && [ -x .venv/bin/python ]; then
  # Same work as the Rust master's (cosim case-b): Case B, tuned gains, 1 ms,
  # the 16 summary inputs read at every step, the 100 recorded variables every
  # 10th step, in memory, no CSV; for the three plant solvers.
  for solver in 3 1 2; do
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
