#!/usr/bin/env bash
# Plans every example of examples/plans/ (those needing ../shared/models only where it exists),
# writes its `wbp view` page and a screenshot of the page in headless Chromium into
# docs/images/view_<example>.png (docs/view.md). Run after a build:
#   bash scripts/view_screenshots.sh [BUILD_DIR [PATTERN]]   (default: build, every example)
# PATTERN, a shell glob, keeps only the examples whose name matches it (e.g. 'humanoid_*').
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
wbp="$build/tools/wbp/wbp"
out="$build/view_screenshots"
mkdir -p "$out" "$root/docs/images"
package_root="$out/packages"
if [[ -d "$root/../shared/models" ]]; then
  mkdir -p "$package_root/example-robot-data/robots"
  for pair in solo_description:solo12 hyq_description:hyq panda_description:panda; do
    ln -sfn "$(cd "$root/../shared/models/${pair#*:}" && pwd)" \
      "$package_root/example-robot-data/robots/${pair%%:*}"
  done
fi
for spec in "$root"/examples/plans/*.yaml; do
  name="$(basename "$spec" .yaml)"
  # shellcheck disable=SC2053
  [[ $name == ${2:-*} ]] || continue
  if grep -q "shared/models" "$spec" && [[ ! -d "$root/../shared/models" ]]; then
    echo "skip $name: ../shared/models is absent"
    continue
  fi
  # A plan newer than its spec and than wbp is reused.
  if [[ ! "$out/$name.plan.json" -nt "$spec" || ! "$out/$name.plan.json" -nt "$wbp" ]]; then
    # Exit 2 writes the plan marked unsolved (e.g. a time limit): shown as such on its page.
    "$wbp" plan "$spec" -o "$out/$name.plan.json" > "$out/$name.plan.log" 2>&1 || {
      echo "$name: wbp plan exited $? (see $out/$name.plan.log)"
      [[ -f "$out/$name.plan.json" ]] || continue
    }
  fi
  "$wbp" view "$out/$name.plan.json" -o "$out/$name.html" --package-path "$package_root"
  # The middle of the motion, knot (N - 1) / 2.
  knots="$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['knots']))" \
    "$out/$name.plan.json")"
  chromium --headless=new --no-sandbox --use-gl=angle --use-angle=swiftshader \
    --enable-unsafe-swiftshader --window-size=1200,700 --virtual-time-budget=5000 \
    --hide-scrollbars --screenshot="$root/docs/images/view_$name.png" \
    "file://$out/$name.html#knot=$(((knots - 1) / 2))" > /dev/null 2>&1
  echo "docs/images/view_$name.png ($(stat -c %s "$root/docs/images/view_$name.png") bytes)"
done
