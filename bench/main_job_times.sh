#!/usr/bin/env bash
# Times the main job (the README's first command without set-up: the shuttle minimum-time route
# with its plots) RUNS times, with the host's speed measured before and after by one thread
# factorising the 103-interval KKT system (bench_kkt), since a VM's speed can change by more than
# twice within minutes. Prints each run's wall time, iterations and t_f, then min/median/max.
#
# Usage: bench/main_job_times.sh [RUNS] [BUILD_DIR]     (defaults: 10, build)
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-10}"
build="${2:-build}"
dcol="$build/apps/dcol/dcol"
kkt="$build/bench/bench_kkt"
[[ -x "$dcol" ]] || { echo "no $dcol: build first (scripts/setup.sh $build)" >&2; exit 2; }
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

host_speed() {
  if [[ -x "$kkt" ]]; then
    "$kkt" --benchmark_filter='BM_KktSparseLdlt/intervals:103$' --benchmark_min_time=0.3 2>/dev/null |
      awk '/^BM_/ {print $2 " " $3}'
  else
    echo "(no bench_kkt)"
  fi
}

echo "host speed before: one 103-interval KKT factorisation and solve in $(host_speed)"
times=()
for ((i = 1; i <= runs; ++i)); do
  start=$(date +%s.%N)
  "$dcol" solve data/problems/shuttle/min_time.yaml -o "$out/run" --quiet >"$out/summary" 2>&1 ||
    { cat "$out/summary" >&2; exit 1; }
  end=$(date +%s.%N)
  seconds=$(awk -v a="$start" -v b="$end" 'BEGIN {printf "%.2f", b - a}')
  times+=("$seconds")
  line=$(grep -m1 '^shuttle_min_time:' "$out/summary")
  echo "run $i: $seconds s, $(sed -E 's/.*objective ([0-9.]+) after ([0-9]+) iterations.*/t_f \1 s, \2 iterations/' <<<"$line")"
done
echo "host speed after: $(host_speed)"
printf '%s\n' "${times[@]}" | sort -g |
  awk '{t[NR] = $1} END {printf "%d runs: min %.2f s, median %.2f s, max %.2f s\n", NR, t[1], (NR % 2 ? t[(NR + 1) / 2] : (t[NR / 2] + t[NR / 2 + 1]) / 2), t[NR]}'
