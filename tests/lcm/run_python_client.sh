#!/bin/sh
# The Python example client (examples/python/wbp_request.py) against `wbp serve`, on the bus of
# run_isolated.sh. Skips (77) with a message when Python's `lcm` package is not importable.
# Usage: run_python_client.sh WBP_EXE SOURCE_DIR PYTHON_TYPES_DIR
wbp=$1 source=$2 types=$3
if ! python3 -c 'import lcm' 2>/dev/null; then
  echo "SKIP: Python's lcm package is not importable (it is not a Debian package; pip install lcm to run this test)"
  exit 77
fi
log=$(mktemp)
"$wbp" serve --status-interval 0.2 2>"$log" &
server=$!
trap 'kill $server 2>/dev/null; rm -f "$log"' EXIT
sleep 1
PYTHONPATH="$types" python3 "$source/examples/python/wbp_request.py" \
  "$source/tests/lcm/specs/reach.yaml" --timeout 60 > "$log.out" || { cat "$log" "$log.out"; exit 1; }
cat "$log.out"
grep -q ": solved: " "$log.out" && grep -q "shoulder_pitch" "$log.out"
