#!/usr/bin/env bash
# The replay page's frame cost on a large trace, in this machine's headless chromium: a
# 150-pedestrian plaza trial that lasts the full 6 minutes (Const-Speed at 0.05 m/s never
# arrives), its page size, and the page's own benchmark (#bench=N: N frames spread over the
# trial, each rasterised inside the timing; median, p95, max ms per frame), run R times.
#   scripts/replay_fps.sh [PORCA] [R]
set -euo pipefail
porca=${1:-build/release/apps/porca}
runs=${2:-3}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$porca" run --scenario plaza_150 --planner const-speed --speed 0.05 --seed 1 --trace "$dir/t.json" > /dev/null
"$porca" replay "$dir/t.json" -o "$dir/t.html"
echo "trace $(stat -c %s "$dir/t.json") bytes, page $(stat -c %s "$dir/t.html") bytes"
for _ in $(seq "$runs"); do
  chromium --headless --no-sandbox --disable-gpu --force-device-scale-factor=1 --window-size=1500,1000 \
    --dump-dom "file://$dir/t.html#bench=600" 2>/dev/null | sed -n 's/.*<pre id="bench"[^>]*>\([^<]*\)<.*/\1/p'
done
