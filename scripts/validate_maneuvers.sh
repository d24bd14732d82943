#!/usr/bin/env bash
# Issue 6 validation (long, so not in the test suite: rto_lower took 57 iterations, 456 s on 2
# cores cold; rto_upper and cto stop at their 1-h limit and reach their acceptable points over
# warm-started reruns, 256 and 145 iterations, 3.7 h and 2.5 h on one thread; docs/maneuvers.md
# "Status"): solves the shipped hover maneuvers with DSMS at their default settings, then runs
# the test that reads each written maneuver.csv and checks every terminal and path bound of the file
# (ManeuverValidation.ShippedHoverManeuversMeetEveryBoundInTheirCsv).
#   scripts/validate_maneuvers.sh [OUT_DIR] [names, default rto_lower,rto_upper,cto]
# Needs a build (scripts/build.sh). A maneuver whose summary.json already says converged or
# acceptable is not solved again; one stopped by its time or iteration limit or interrupted
# continues from its solution.json (multipliers and BFGS matrix included), as `proprotor hv` does.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-results/validation_maneuvers}"
names="${2:-rto_lower,rto_upper,cto}"
mkdir -p "$out"
IFS=',' read -ra list <<< "$names"
for n in "${list[@]}"; do
  d="$out/${n}_0kt"
  if [ -f "$d/summary.json" ] && grep -Eq '"status": "(converged|acceptable)"' "$d/summary.json"; then
    echo "$n: already solved ($d)"
    continue
  fi
  guess=()
  if [ -f "$d/solution.json" ] && grep -Eq '"status": "(time_limit|iteration_limit|interrupted)"' "$d/summary.json"; then
    echo "$n: continues from its stopped point ($d)"
    guess=(--guess "$d/solution.json")
  fi
  build/scenarios/proprotor optimize "scenarios/maneuvers/$n.yaml" --method dsms --out "$d" "${guess[@]}" --verbose 1 >> "$out/$n.log" 2>&1 || true
  tail -n 2 "$out/$n.log"
done
PROPROTOR_MANEUVER_RESULTS="$(cd "$out" && pwd)" PROPROTOR_MANEUVERS="$names" \
  build/tests/test_scenarios --gtest_filter='ManeuverValidation.*'
