#!/usr/bin/env bash
# The learned planner's figures: closed-loop evaluation of the shipped checkpoint in the four
# settings, for every prompt style. expert_full (the expert's 14-dish demonstration) is run with
# the expert, random-feasible, GNN-IL and GNN-RL baselines (evaluate's defaults
# models/baselines/gnn_il and gnn_rl, each skipped if absent) and recorded in models/ttp/card.md;
# dynamic, crowded and person prompts for the TTP alone; imported: the authors' own sessions
# (ORIGINAL, default /work/shared/ttp-original-sessions; skipped if absent) through
# `ttp-drake import-original`. Then the policy latency benchmark. Writes
# benchmarks/results/eval_<setting>[_<style>].json and policy.json. Run from the repository root.
# CKPT (default models/ttp) and R (default benchmarks/results) evaluate another checkpoint into
# another directory (how benchmarks/results/attempts/ was written).
set -euo pipefail
BIN=${BIN:-.venv/bin}
ORIGINAL=${ORIGINAL:-/work/shared/ttp-original-sessions}
CKPT=${CKPT:-models/ttp}
R=${R:-benchmarks/results}
mkdir -p "$R"
styles="dynamic crowded person"
if [ -d "$ORIGINAL" ]; then
  nice -n 10 "$BIN/ttp-drake" import-original "$ORIGINAL" --out out/original >/dev/null
  styles="$styles imported:out/original"
fi
for s in unseen_preferences seen more_objects dynamic; do
  nice -n 10 "$BIN/ttp-drake" evaluate --checkpoint "$CKPT" --setting "$s" --num-preferences 20 \
    --episodes 5 --seed 0 --baselines --update-card --no-progress --json "$R/eval_$s.json"
  for st in $styles; do
    name=${st%%:*}
    nice -n 10 "$BIN/ttp-drake" evaluate --checkpoint "$CKPT" --setting "$s" --prompt-style "$st" \
      --num-preferences 20 --episodes 5 --seed 0 --update-card --no-progress --json "$R/eval_${s}_$name.json"
  done
done
nice -n 10 "$BIN/ttp-drake" bench policy --checkpoint "$CKPT" --json $R/policy.json
