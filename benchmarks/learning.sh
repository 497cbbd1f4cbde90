#!/usr/bin/env bash
# The learned planner's figures: closed-loop evaluation of the shipped checkpoint in the
# four settings (with the expert, random-feasible, GNN-IL and GNN-RL baselines: evaluate's
# defaults models/ttp/baselines/gnn_il and gnn_rl, each skipped if absent), and the policy
# latency benchmark. Writes benchmarks/results/eval_<setting>.json and policy.json and
# records the evaluations in models/ttp/card.md. Run from the repository root.
set -euo pipefail
BIN=${BIN:-.venv/bin}
for s in unseen_preferences seen more_objects dynamic; do
  nice -n 10 "$BIN/ttp-drake" evaluate --checkpoint models/ttp --setting "$s" --num-preferences 20 \
    --episodes 5 --seed 0 --baselines --update-card --no-progress --json "benchmarks/results/eval_$s.json"
done
nice -n 10 "$BIN/ttp-drake" bench policy --checkpoint models/ttp --json benchmarks/results/policy.json
