#!/usr/bin/env bash
# Sets up what is missing, builds, and runs the main job: the shuttle-arm-satellite manoeuvre in
# minimum time (data/problems/shuttle/min_time.yaml: continuation from the linear guess, then
# grid refinement), writing results/shuttle_min_time/ (result.json, trajectory.csv, plots).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
./build/apps/dcol/dcol solve data/problems/shuttle/min_time.yaml -o results/shuttle_min_time --quiet
