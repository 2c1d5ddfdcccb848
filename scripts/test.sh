#!/usr/bin/env bash
# Runs every test of the project on a fresh machine: set-up (Debian packages,
# Python venv, both FMUs), Rust tests of every crate, the Python tests.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
scripts/setup.sh
cargo test --workspace --release
.venv/bin/python -m pytest -q scripts/tests
scripts/cross.sh
