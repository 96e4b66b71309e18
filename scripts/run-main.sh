#!/usr/bin/env bash
# Sets up what is missing, builds, and runs the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
./build/apps/examples/validation_problems
