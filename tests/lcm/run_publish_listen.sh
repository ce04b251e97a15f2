#!/bin/sh
# `wbp publish` of a plan file reaches `wbp listen` (on the bus of run_isolated.sh): plans the
# quick flight of tests/lcm/specs/flight.yaml, publishes it and checks the listener's line.
# Usage: run_publish_listen.sh WBP_EXE SOURCE_DIR
wbp=$1 source=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$wbp" plan "$source/tests/lcm/specs/flight.yaml" -o "$dir/flight.json" > "$dir/plan.log" ||
  { cat "$dir/plan.log"; exit 1; }
"$wbp" listen --count 1 --timeout 30 --channel WBP_PLAN > "$dir/listen.out" 2> "$dir/listen.err" &
listener=$!
# Publish once the listener is subscribed (it says so on stderr).
tries=0
until grep -q listening "$dir/listen.err" 2>/dev/null || [ $tries -ge 400 ]; do
  sleep 0.05; tries=$((tries + 1))
done
"$wbp" publish "$dir/flight.json" || exit 1
wait $listener
cat "$dir/listen.out"
grep -q "^WBP_PLAN lcmt_wbp_plan id= model=wbp_quadruped knots=6 contacts=0 solved=true" \
  "$dir/listen.out"
