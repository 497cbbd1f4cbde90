"""Markdown tables of the closed-loop evaluations in benchmarks/results/eval_*.json.

    python benchmarks/learning_table.py           # every policy's row per setting (learning.md)
    python benchmarks/learning_table.py --short   # the README's one row per setting
    python benchmarks/learning_table.py --styles  # the TTP per prompt style and setting (README)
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
STYLES = ("expert_full", "dynamic", "crowded", "person", "imported")
# The styles table adds the edit distance to the closest plan the prompt allows (evaluate's
# consistent_inverse_edit_distance; docs/prompts.md), after the paper's.
STYLE_KEYS = (*KEYS[:2], "consistent_inverse_edit_distance", *KEYS[2:])
TARGETS = {"packing_efficiency": 0.98, "inverse_edit_distance": 0.95, "temporal_efficiency": 0.95,
           "consistent_inverse_edit_distance": 0.95}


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


def styles() -> str:
    """One row per prompt style and setting (the TTP; `eval_<setting>.json` is expert_full);
    a metric below its target (PE 0.98, both inverse edits 0.95, TE 0.95) is in bold."""
    rows = ["| prompt style | setting | episodes | PE | inv. edit | consistent inv. edit | TE | cat. acc. "
            "| invalid | failed |", "|---|---|---|---|---|---|---|---|---|---|"]
    for st in STYLES:
        for s in SETTINGS:
            f = RESULTS / (f"eval_{s}.json" if st == "expert_full" else f"eval_{s}_{st}.json")
            if not f.is_file():
                continue
            p = json.loads(f.read_text())["policies"]["ttp"]

            def cell(k, p=p):
                if k not in p:  # a report written before the metric existed
                    return "-"
                v = f"{p[k]:.3f}"
                return f"**{v}**" if p[k] < TARGETS.get(k, 0.0) else v
            rows.append(f"| {st} | {s} | {p['episodes']} | " + " | ".join(cell(k) for k in STYLE_KEYS) + " |")
    return "\n".join(rows)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--short", action="store_true")
    ap.add_argument("--styles", action="store_true")
    args = ap.parse_args()
    print(styles() if args.styles else short(load()) if args.short else full(load()))
