"""Markdown tables of the closed-loop evaluations in benchmarks/results/eval_*.json.

    python benchmarks/learning_table.py           # every policy's row per setting (learning.md)
    python benchmarks/learning_table.py --short   # the README's one row per setting
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results"
SETTINGS = ("unseen_preferences", "seen", "more_objects", "dynamic")
KEYS = ("packing_efficiency", "inverse_edit_distance", "temporal_efficiency", "category_accuracy",
        "invalid_rate", "failure_rate")
LABEL = {"more_objects": "more_objects (15-18 dishes)", "dynamic": "dynamic (partial visibility)"}


def load() -> dict[str, dict]:
    return {s: json.loads((RESULTS / f"eval_{s}.json").read_text()) for s in SETTINGS}


def full(reports: dict[str, dict]) -> str:
    rows = ["| setting | policy | " + " | ".join(k.replace("_", " ") for k in KEYS) + " |",
            "|---|---|" + "---|" * len(KEYS)]
    for s, r in reports.items():
        for name, p in r["policies"].items():
            rows.append(f"| {s} | {name} | " + " | ".join(f"{p[k]:.3f}" for k in KEYS) + " |")
    return "\n".join(rows)


def short(reports: dict[str, dict]) -> str:
    rows = ["| setting | TTP PE | TTP inv. edit | TTP TE | TTP cat. acc. | GNN-IL PE | GNN-IL inv. edit "
            "| GNN-RL PE | GNN-RL inv. edit | random PE |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for s, r in reports.items():
        p = r["policies"]
        cells = [p["ttp"][k] for k in KEYS[:4]]
        for b in ("gnn_il", "gnn_rl"):
            row = p.get(b, {"packing_efficiency": float("nan"), "inverse_edit_distance": float("nan")})
            cells += [row["packing_efficiency"], row["inverse_edit_distance"]]
        cells.append(p["random"]["packing_efficiency"])
        rows.append(f"| {LABEL.get(s, s)} | " + " | ".join(f"{c:.3f}" for c in cells) + " |")
    return "\n".join(rows)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--short", action="store_true")
    args = ap.parse_args()
    print(short(load()) if args.short else full(load()))
