#!/bin/sh
# Benches the straight planner against swbfo on this example's scenarios, through the plugin,
# and checks that both ran: straight reaches the open field's goal and stops before the disc,
# which swbfo goes round.
#   ./bench.sh [FORAGE [PLUGIN [OUT]]]   (defaults: forage on PATH, build/libstraight.so, bench-out)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
forage=${1:-forage}
plugin=${2:-build/libstraight.so}
out=${3:-bench-out}
rm -rf "$out"
"$forage" bench --plugin "$plugin" --planners 'straight,straight[clearance=3],swbfo' \
  --scenarios "$here/scenarios" --seeds 1-2 --threads 2 --quiet --out "$out"
cat "$out/report.md"
# runs.csv: a row per run; check each planner's outcome on each scenario.
expect() {  # scenario planner status
  n=$(grep -c "^$1,$2,.*,$3," "$out/runs.csv" || true)
  if [ "$n" != 2 ]; then
    echo "bench.sh: expected 2 runs of $2 on $1 to end $3, found $n" >&2
    exit 1
  fi
}
expect open straight reached
expect disc straight stuck
expect disc swbfo reached
echo "bench.sh: ok"
