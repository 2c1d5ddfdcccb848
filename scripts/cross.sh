#!/usr/bin/env bash
# The FMUs for Windows and ARM Linux, built and tried as their users would.
#
# 1. Installs (apt-get, idempotent) Debian's Rust 1.96 (rustc-web, cargo-web,
#    rust-web-src: std's source for -Zbuild-std; rustup cannot add targets
#    here), the MinGW-w64 and aarch64 GNU toolchains, wine and qemu-user.
# 2. Builds every FMU of fmu/fmus.txt for x86_64-win7-windows-gnu and
#    aarch64-unknown-linux-gnu with Debian's cargo (RUSTC_BOOTSTRAP=1,
#    -Zbuild-std=std,panic_abort) into target/cross; rustup's cargo, first on
#    PATH, is kept out of these builds.
# 3. Packages them with fmu-packager:
#    build/fmus-all/<id>.fmu      linux64 (x86-64, with its x86-64-v3 sibling),
#                                 win64, aarch64-linux (the FMI 3.0 folder name)
#    build/fmus-aarch64/<id>.fmu  the ARM binary in binaries/linux64: the folder
#                                 FMI 2.0 importers on ARM Linux load (fmpy,
#                                 the FMI Library), so one FMU cannot hold both
#                                 x86-64 and ARM Linux binaries for them.
# 4. Tests (unless --no-test): tests/cross/cross_master.c, a C master built for
#    each platform (host cc, MinGW gcc, aarch64-linux-gnu-gcc), runs two closed
#    loops for 1 s at 1 ms natively from build/fmus-all (linux64), under wine
#    from build/fmus-all (win64) and under qemu-aarch64 from build/fmus-aarch64
#    (linux64): the rigid default of the plant and the controller, and the
#    realistic robot through the sensors FMU (elastic cables of a rope 100
#    times stiffer than the default, encoder feedback
#    with stretch compensation and the tuned gains, presets/sensors.txt:
#    quantisation, seeded noise, a delay). Each trajectory is compared with the
#    native one, and the native one with the Rust master's
#    (tests/cross/compare.awk: "bit for bit", else the largest differences).
#    The C master must equal the Rust master and the ARM run the native one
#    bit for bit in every column; the Windows run under wine may differ by
#    1e-9 in the pose (wine's msvcrt libm, not glibc's), and by 1e-6 m in the
#    realistic loop, where an ulp of the sensors' noise (ln, cos) can move an
#    encoder reading by a count (0.54 um of cable). Then `fmpy validate` on every FMU (the sensors' too).
#
# Usage: scripts/cross.sh [--no-test]
# Under CI (CI=true) a tool that is missing after the install fails the run;
# elsewhere the script says what to install, prints a `SKIPPED:` line (which
# scripts/test.sh counts) and stops with status 0.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
test_them=1
case "${1:-}" in
  "") ;;
  --no-test) test_them=0 ;;
  *) echo "usage: scripts/cross.sh [--no-test]" >&2; exit 2 ;;
esac

# --- 1. tools -----------------------------------------------------------------
# Debian package: a file it installs that the build or the test runs.
tools=(
  "rustc-web:/usr/bin/rustc" "cargo-web:/usr/bin/cargo"
  "rust-web-src:/usr/lib/rustlib/src/rust/library/Cargo.lock"
  "gcc-mingw-w64-x86-64:/usr/bin/x86_64-w64-mingw32-gcc"
  "gcc-aarch64-linux-gnu:/usr/bin/aarch64-linux-gnu-gcc"
  "libc6-dev-arm64-cross:/usr/aarch64-linux-gnu/lib/libc.so"
  "wine64:/usr/lib/wine/wine64" "wine:/usr/bin/wine"
  "qemu-user:/usr/bin/qemu-aarch64"
)
missing() {
  for t in "${tools[@]}"; do [ -e "${t#*:}" ] || echo "${t%%:*}"; done
}
need=($(missing))
if [ ${#need[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
  echo "cross: installing ${need[*]}"
  if ! { $sudo apt-get update -qq &&
         DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
           "${need[@]}" >/dev/null; }; then
    echo "cross: apt-get install ${need[*]} failed" >&2
  fi
  need=($(missing))
fi
if [ ${#need[@]} -gt 0 ]; then
  echo "cross: missing Debian packages: ${need[*]} (apt-get install ${need[*]})" >&2
  if [ "${CI:-}" = true ]; then exit 1; fi
  # The marker scripts/test.sh counts.
  echo "SKIPPED: scripts/cross.sh: missing Debian packages ${need[*]} (apt-get install ${need[*]})"
  exit 0
fi

mapfile -t ids < <(sed -e 's/#.*//' -e 's/[[:space:]]//g' fmu/fmus.txt | grep -v '^$')
target="${CARGO_TARGET_DIR:-$here/target}"
cross_target="$target/cross"
rust_targets=(x86_64-win7-windows-gnu aarch64-unknown-linux-gnu)

# --- 2. cross builds ----------------------------------------------------------
packages=()
for id in "${ids[@]}"; do packages+=(-p "$id"); done
for rust_target in "${rust_targets[@]}"; do
  echo "cross: building ${ids[*]} for $rust_target (Debian's cargo, -Zbuild-std)"
  # Only Debian's toolchain on PATH; the caller's flags are left out.
  env -u RUSTFLAGS -u CARGO_ENCODED_RUSTFLAGS -u CARGO_BUILD_TARGET -u RUSTC_WRAPPER \
    PATH=/usr/bin:/bin RUSTC=/usr/bin/rustc RUSTDOC=/usr/bin/rustdoc RUSTC_BOOTSTRAP=1 \
    CARGO_TARGET_DIR="$cross_target" \
    CARGO_TARGET_X86_64_WIN7_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc \
    CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc \
    /usr/bin/cargo build --quiet --profile fmu -Zbuild-std=std,panic_abort \
      --target "$rust_target" "${packages[@]}"
  echo "cross: $rust_target done after ${SECONDS} s"
done

# --- 3. packaging -------------------------------------------------------------
packager=(cargo run -q --release -p fmu-packager -- --cross-target-dir "$cross_target")
"${packager[@]}" --platforms all --out build/fmus-all "${ids[@]}"
"${packager[@]}" --platforms linux64-aarch64 --no-build --out build/fmus-aarch64 "${ids[@]}"

[ "$test_them" = 1 ] || exit 0

# --- 4. closed loops on each platform ----------------------------------------
work="$here/build/cross-test"
rm -rf "$work/fmus"
mkdir -p "$work"
for edition in all aarch64; do
  for id in "${ids[@]}"; do
    mkdir -p "$work/fmus/$edition/$id"
    (cd "$work/fmus/$edition/$id" && unzip -q "$here/build/fmus-$edition/$id.fmu")
  done
done
# Both editions carry the same ARM build.
for id in "${ids[@]}"; do
  cmp "$work/fmus/all/$id/binaries/aarch64-linux/$id.so" \
      "$work/fmus/aarch64/$id/binaries/linux64/$id.so"
done
master=tests/cross/cross_master.c
flags=(-std=c99 -O2 -Wall -Wextra -Werror)
cc "${flags[@]}" -o "$work/master-linux64" "$master" -ldl
x86_64-w64-mingw32-gcc "${flags[@]}" -o "$work/master-win64.exe" "$master"
aarch64-linux-gnu-gcc "${flags[@]}" -o "$work/master-aarch64" "$master" -ldl

step=1e-3 stop=1
all="$work/fmus/all" arm="$work/fmus/aarch64"
# wine: its own prefix in build/, no Mono/Gecko install prompts, Windows paths.
export WINEPREFIX="$work/wine-prefix" WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml="
win() { winepath -w "$1" 2>/dev/null; }
compare() {
  awk -F, -v name="$1" -v reference="$2" -v tolerance="$3" -f tests/cross/compare.awk "$4" "$5"
}
# A preset file as the C master's INSTANCE.NAME=VALUE arguments.
settings() { sed -e 's/#.*//' -e 's/[[:space:]]//g' "$2" | grep = | sed "s/^/$1./"; }

# Two loops on each platform: the rigid default (plant -> controller), and
# the realistic robot through the sensors FMU (plant -> sensors ->
# controller: elastic cables, encoder feedback with stretch compensation and
# the tuned gains, the imperfect encoders of presets/sensors.txt with their
# seeded noise and one step of delay). Its rope is 100 times the default's
# stiffness and damping (the controller's EA with it): with the default rope
# the tuned gains do not hold the loop (docs/model.md section 11), the
# tensions saturate within the first second and the run amplifies any
# difference of round-off, which is then all a comparison would show.
printf 'cable_model = 1\nEA = 8.2051e7\ncable_damping = 164102\n' >"$work/plant-realistic.txt"
{ cat presets/tuned.txt; printf 'feedback = 1\nstretch_compensation = true\nEA = 8.2051e7\n'; } \
  >"$work/controller-realistic.txt"
realistic=($(settings plant "$work/plant-realistic.txt") $(settings controller "$work/controller-realistic.txt")
  $(settings sensors presets/sensors.txt))
for loop in rigid realistic; do
  if [ "$loop" = rigid ]; then
    extra=() extra_win=() extra_arm=()
    rust=(--plant build/fmus-all/cogiro_plant.fmu --controller build/fmus-all/cogiro_controller.fmu)
  else
    extra=(--sensors "$all/cogiro_sensors" "${realistic[@]}")
    extra_win=(--sensors "$(win "$all/cogiro_sensors")" "${realistic[@]}")
    extra_arm=(--sensors "$arm/cogiro_sensors" "${realistic[@]}")
    rust=(--fmu plant=build/fmus-all/cogiro_plant.fmu --fmu sensors=build/fmus-all/cogiro_sensors.fmu
      --fmu controller=build/fmus-all/cogiro_controller.fmu
      --connections master/connections/cogiro-sensors.txt
      --preset plant="$work/plant-realistic.txt" --preset controller="$work/controller-realistic.txt"
      --preset sensors=presets/sensors.txt)
  fi
  "$work/master-linux64" "$all/cogiro_plant" "$all/cogiro_controller" linux64 $step $stop \
    "$work/$loop-linux64.csv" "${extra[@]}"
  echo "cross: $loop: linux64 closed loop ($(($(wc -l <"$work/$loop-linux64.csv") - 1)) points)"
  wine "$work/master-win64.exe" "$(win "$all/cogiro_plant")" "$(win "$all/cogiro_controller")" \
    win64 $step $stop "$(win "$work/$loop-win64.csv")" "${extra_win[@]}"
  qemu-aarch64 -L /usr/aarch64-linux-gnu "$work/master-aarch64" \
    "$arm/cogiro_plant" "$arm/cogiro_controller" linux64 $step $stop "$work/$loop-aarch64.csv" \
    "${extra_arm[@]}"
  # The C master against the project's Rust master (same columns), then each
  # platform against the native run.
  cargo run -q --release -p cogiro-cosim --bin cosim -- run -q --no-fmu-logging "${rust[@]}" \
    --step $step --stop $stop --record plant.pose --record plant.velocity \
    --record controller.torque --csv "$work/$loop-rust-master.csv" >/dev/null
  compare "$loop: linux64 C master" "Rust master" 0 "$work/$loop-rust-master.csv" "$work/$loop-linux64.csv"
  compare "$loop: aarch64" "native linux64 run" 0 "$work/$loop-linux64.csv" "$work/$loop-aarch64.csv"
  # wine's libm moves a value by an ulp; in the realistic loop the encoders
  # then read the count next to the native run's where the noisy angle lies
  # within that ulp of a count's edge: one count of presets/sensors.txt,
  # 2 pi / 262144 rad, is 0.54 um of cable at r = 0.0225 m/rad.
  win_tolerance=1e-9
  [ "$loop" = rigid ] || win_tolerance=1e-6
  compare "$loop: win64" "native linux64 run" $win_tolerance "$work/$loop-linux64.csv" "$work/$loop-win64.csv"
done

echo "cross: tested after ${SECONDS} s"
# FMPY: another fmpy (e.g. a shared venv's), default the worktree's .venv.
fmpy=${FMPY:-.venv/bin/fmpy}
if [ -x "$fmpy" ]; then
  for fmu in build/fmus-all/*.fmu build/fmus-aarch64/*.fmu; do
    report=$("$fmpy" validate "$fmu" 2>&1) || { echo "$report" >&2; exit 1; }
    echo "cross: fmpy validate $fmu: ${report:-clean}"
  done
elif [ "${CI:-}" = true ]; then
  echo "cross: $fmpy missing (run scripts/setup.sh)" >&2
  exit 1
else
  echo "SKIPPED: scripts/cross.sh: fmpy validate: $fmpy missing (run scripts/setup.sh)"
fi
