#!/usr/bin/env bash
# Times the whole Case B run (trajectory + 2 s at 1 ms, tuned gains) through
# the Rust master and both FMUs (master/benches/case_b.rs, release), then the
# same run through the fmpy master, each with the plant's three solvers
# (solver = 3: Kutta 3(2) with error control, the default; solver = 1:
# Dormand-Prince 5(4); solver = 2: RK3 in fixed 1 ms substeps), at the FMU's
# default tolerance.
# On a CPU of level x86-64-v3 (AVX2, FMA, BMI2, MOVBE), also the Rust master
# with FMUs built for that level (fmu-packager --target-cpu x86-64-v3, into
# build/fmus-x86-64-v3), after checking that they give the same results bit
# for bit (same CSV and summary as the portable FMUs, from cosim case-b).
# Usage: scripts/bench.sh [RUNS]   (needs build/fmus/*.fmu: scripts/setup.sh)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
runs=${1:-3}
echo "== Rust master, portable x86-64 FMUs (cargo bench -p cogiro-cosim --bench case_b -- $runs)"
cargo bench -q -p cogiro-cosim --bench case_b -- "$runs"

v3=(avx2 fma bmi1 bmi2 movbe f16c abm)
has_v3=1
for flag in "${v3[@]}"; do
  grep -qw "$flag" /proc/cpuinfo || has_v3=0
done
if [ "$has_v3" = 1 ]; then
  echo "== FMUs for x86-64-v3 (fmu-packager --target-cpu x86-64-v3 --out build/fmus-x86-64-v3)"
  cargo run -q --release -p fmu-packager -- --target-cpu x86-64-v3 --out build/fmus-x86-64-v3 \
    cogiro_plant cogiro_controller >/dev/null
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  for build in fmus fmus-x86-64-v3; do
    cargo run -q --release -p cogiro-cosim -- case-b --preset tuned --quiet \
      --plant "build/$build/cogiro_plant.fmu" --controller "build/$build/cogiro_controller.fmu" \
      --out "$tmp/$build" >/dev/null
    # The summary without its wall-clock fields.
    grep -v -e wall_time_s -e real_time_factor "$tmp/$build/case-b-tuned-summary.json" >"$tmp/$build.json"
  done
  if cmp -s "$tmp/fmus/case-b-tuned.csv" "$tmp/fmus-x86-64-v3/case-b-tuned.csv" \
    && cmp -s "$tmp/fmus.json" "$tmp/fmus-x86-64-v3.json"; then
    echo "x86-64-v3 FMUs: Case B CSV and summary identical to the portable FMUs'"
  else
    echo "x86-64-v3 FMUs: Case B results DIFFER from the portable FMUs'" >&2
    exit 1
  fi
  echo "== Rust master, x86-64-v3 FMUs (COGIRO_FMU_DIR=build/fmus-x86-64-v3)"
  COGIRO_FMU_DIR="$here/build/fmus-x86-64-v3" cargo bench -q -p cogiro-cosim --bench case_b -- "$runs"
else
  echo "== this CPU is not x86-64-v3: the x86-64-v3 FMUs were not timed"
fi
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
