#!/usr/bin/env bash
# cmake --install of BUILD_DIR into a fresh prefix, then a tiny outside project found with
# find_package(porca) builds against it and runs one trial: the libraries, the headers and
# porcaConfig.cmake are enough on their own.
#   tests/install/install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/lib/cmake/porca/porcaConfig.cmake"
test -f "$work/prefix/include/porca/planners/planner_spec.h"
cmake -S "$src/tests/install/project" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/consumer" -j2 > "$work/build.log" || { cat "$work/build.log"; exit 1; }
line=$("$work/consumer/consumer" "$src/scenarios/oncoming_crowd.json" reactive)
echo "$line"
# The same trial as the porca binary in the build tree runs.
expected=$("$build/apps/porca" run --scenario "$src/scenarios/oncoming_crowd.json" --planner reactive --seed 7 |
  python3 -c 'import json,sys; j=json.load(sys.stdin); print(j["travel_time_s"], j["collisions"])')
got=$(echo "$line" | python3 -c 'import json,sys; j=json.load(sys.stdin); print(j["travel_time_s"], j["collisions"])')
[ "$expected" = "$got" ] || { echo "install_test: consumer $got, porca $expected"; exit 1; }
# The Python package, where it was built: importable from the prefix alone, the same trial.
if [ -d "$work/prefix/lib/python3/dist-packages/porca" ]; then
  py=$(PYTHONPATH="$work/prefix/lib/python3/dist-packages" /usr/bin/python3 -c "
import porca, sys
r = porca.run_trial(sys.argv[1], 'reactive', 7).result()
print(r['travel_time_s'], r['collisions'])" "$src/scenarios/oncoming_crowd.json")
  [ "$expected" = "$py" ] || { echo "install_test: installed Python module $py, porca $expected"; exit 1; }
fi
echo "install_test: ok"
