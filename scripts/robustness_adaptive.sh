#!/usr/bin/env bash
# The adaptive planner in every world of the robustness table (docs/PROTOCOL_ADAPTIVE.md): the
# runs of scripts/robustness.sh with pomdp-adaptive alone, into runs/robustness/adaptive_*, each
# resumed when started. The oracle and the five planners' rows come from scripts/robustness.sh's
# own runs; scripts/make_robustness.py reads both.
#   scripts/robustness_adaptive.sh DATA [PORCA_BINARY]     (from the repository root, as robustness.sh)
set -euo pipefail

ROBUSTNESS_PLANNERS=pomdp-adaptive ROBUSTNESS_TAG=adaptive_ exec "$(dirname "$0")/robustness.sh" "$@"
