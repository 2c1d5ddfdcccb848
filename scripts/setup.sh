#!/usr/bin/env bash
# One-time set-up of a fresh machine, idempotent: Debian packages (libclang for
# the fmi crate's bindgen, valgrind for the memory check, libtbb12 for ecospy), the Python venv
# with pinned packages, and the two FMUs in build/fmus/.
# Usage: scripts/setup.sh [--no-fmus]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"

need=()
dpkg -s libclang-dev >/dev/null 2>&1 || need+=(libclang-dev)
command -v valgrind >/dev/null 2>&1 || need+=(valgrind)
# Debian's own python3 needs python3-venv for `python3 -m venv`; the C
# compiler builds the variadic test logger of the export layer (cc crate).
python3 -c 'import ensurepip' >/dev/null 2>&1 || need+=(python3-venv)
command -v cc >/dev/null 2>&1 || need+=(build-essential)
# ecospy's native library links Intel TBB (the cross-master tests run ecos).
dpkg -s libtbb12 >/dev/null 2>&1 || need+=(libtbb12)
if [ ${#need[@]} -gt 0 ]; then
  echo "setup: installing ${need[*]}"
  if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${need[@]}" >/dev/null
fi

venv="$here/.venv"
stamp="$venv/.requirements-installed"
if [ ! -x "$venv/bin/python" ]; then
  echo "setup: creating the Python venv in .venv"
  python3 -m venv "$venv"
fi
if [ ! -f "$stamp" ] || [ scripts/requirements.txt -nt "$stamp" ]; then
  echo "setup: installing scripts/requirements.txt"
  "$venv/bin/pip" install -q --upgrade pip
  "$venv/bin/pip" install -q -r scripts/requirements.txt
  touch "$stamp"
fi

if [ "${1:-}" != "--no-fmus" ]; then
  echo "setup: building the FMUs into build/fmus (each model twice: portable and x86-64-v3)"
  cargo run -q --release -p fmu-packager -- --out build/fmus --all   # the FMUs of fmu/fmus.txt
fi
