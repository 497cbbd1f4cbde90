"""Ablations of the instance encoding and of slot attention, as one command.

    python benchmarks/ablations.py [--data DIR] [--minutes M] [--out benchmarks/results]

Every variant starts from the same base config (the shipped one, `models/recipes/ttp.yaml`),
changes one thing, trains for the same wall-clock budget on the same data (fresh: generated
from `models/recipes/training_preferences.yaml` unless --data is given) and is measured the same
way: teacher-forced category accuracy on held-out validation preferences, and closed-loop
metrics on unseen-test preferences. Writes `ablations.json`, `ablations.md` (a table) and
`ablations.png` (a bar plot) under --out. Whatever direction the results go, they are printed
as measured.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

VARIANTS: dict[str, dict] = {
    "base (the shipped config)": {},
    "no category-biased attention (slots only)": {"memory": "slots", "category_bias": False},
    "plain MLP encoders (no Fourier)": {"category_encoding": "mlp", "pose_encoding": "mlp"},
    "one-hot category instead of bbox": {"category_encoding": "onehot"},
    "timestep: none": {"timestep_encoding": "none"},
    "timestep: learned": {"timestep_encoding": "learned"},
    "no slot attention (prompt tokens only)": {"use_slots": False},
}
KEYS = ("val_category_accuracy", "packing_efficiency", "inverse_edit_distance", "temporal_efficiency",
        "category_accuracy")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--data", help="session directory (default: generate fresh data)")
    p.add_argument("--preferences", default=str(ROOT / "models/recipes/training_preferences.yaml"))
    p.add_argument("--sessions-per-preference", type=int, default=10)
    p.add_argument("--config", default=str(ROOT / "models/recipes/ttp.yaml"))
    p.add_argument("--minutes", type=float, default=2.0, help="training budget per variant")
    p.add_argument("--eval-preferences", type=int, default=20)
    p.add_argument("--eval-episodes", type=int, default=2)
    p.add_argument("--only", nargs="*", help="run only variants whose name contains one of these")
    p.add_argument("--out", default=str(ROOT / "benchmarks/results"))
    args = p.parse_args(argv)

    import torch

    from ttp_drake.io import write_bytes_atomic, write_json_atomic, write_text_atomic
    from ttp_drake.learning import config as config_mod
    from ttp_drake.learning.evaluate import LearnedPolicy, evaluate_policy, make_cases
    from ttp_drake.learning.train import Trainer
    from ttp_drake.task import preferences
    from ttp_drake.task.generate import generate

    base = config_mod.load(args.config)
    tmp = tempfile.TemporaryDirectory()
    data = Path(args.data) if args.data else Path(tmp.name) / "data"
    if not args.data:
        generate(data, preferences.load(args.preferences), args.sessions_per_preference, "full", 0,
                 progress=True)
    from ttp_drake.learning.data import load_samples

    samples = load_samples(data, True, progress=True)
    cases = make_cases(list(preferences.unseen_test()[: args.eval_preferences]), args.eval_episodes,
                       "unseen_preferences", 2024)
    rows = []
    for name, change in VARIANTS.items():
        if args.only and not any(o in name for o in args.only):
            continue
        cfg = config_mod.Config(dataclasses.replace(base.model, **change),
                                dataclasses.replace(base.train, max_minutes=args.minutes,
                                                    max_updates=10**9, patience=10**6))
        t0 = time.perf_counter()
        tr = Trainer(data, Path(tmp.name) / f"ck{len(rows)}", cfg, progress=False,
                     command="benchmarks/ablations.py", samples=samples)
        res = tr.run()
        from ttp_drake.learning import checkpoint as ck

        model, mcfg, _card = ck.load_model(tr.out)  # the best validation weights
        torch.set_num_threads(cfg.train.threads)
        r = evaluate_policy(LearnedPolicy(model, mcfg), cases, "unseen_preferences")
        row = {"variant": name, "change": change, "updates": res["updates"],
               "train_s": res["elapsed_s"], "wall_s": time.perf_counter() - t0,
               "val_category_accuracy": res["best_val"].get("val_category_accuracy", float("nan")),
               **{k: r[k] for k in KEYS[1:]}, "invalid_rate": r["invalid_rate"]}
        rows.append(row)
        print(f"{name}: " + ", ".join(f"{k} {row[k]:.3f}" for k in KEYS), flush=True)
    tmp.cleanup()

    out = Path(args.out)
    report = {"command": "python benchmarks/ablations.py " + " ".join(argv or sys.argv[1:]),
              "minutes_per_variant": args.minutes, "eval": f"{args.eval_preferences} unseen preferences x "
              f"{args.eval_episodes} episodes", "base_config": args.config, "rows": rows}
    write_json_atomic(out / "ablations.json", report)
    md = ["| variant | updates | val category acc. | PE | inverse ED | TE | category acc. (rollout) |",
          "|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r['variant']} | {r['updates']} | " + " | ".join(f"{r[k]:.3f}" for k in KEYS) + " |")
    write_text_atomic(out / "ablations.md", "\n".join(md) + "\n")

    import io

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 4))
    w = 0.8 / len(KEYS)
    for i, k in enumerate(KEYS):
        ax.bar([j + i * w for j in range(len(rows))], [r[k] for r in rows], w, label=k)
    ax.set_xticks([j + 0.4 - w / 2 for j in range(len(rows))])
    ax.set_xticklabels([r["variant"].split(" (")[0] for r in rows], rotation=20, ha="right", fontsize=8)
    ax.set_ylim(0, 1.05)
    ax.legend(fontsize=7, loc="lower right")
    ax.set_title(f"Ablations: {args.minutes} min training each, unseen preferences")
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    write_bytes_atomic(out / "ablations.png", buf.getvalue())
    print(f"written: {out}/ablations.json, ablations.md, ablations.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
