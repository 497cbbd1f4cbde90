"""`--device {auto,cpu,cuda}`: where the networks run. auto is CUDA when torch sees a GPU,
else the CPU; asking for CUDA without one is a user error, not a silent fall-back."""

from __future__ import annotations

import torch

from ttp_drake.errors import UserError

CHOICES = ("auto", "cpu", "cuda")


def resolve(name: str | torch.device | None = "auto") -> torch.device:
    if isinstance(name, torch.device):
        return name
    name = name or "auto"
    if name not in CHOICES:
        raise UserError(f"--device: {name!r}: must be one of {', '.join(CHOICES)}")
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if name == "cuda" and not torch.cuda.is_available():
        raise UserError("--device: 'cuda': torch sees no CUDA device here (torch "
                        f"{torch.__version__}; use --device cpu or auto)")
    return torch.device(name)
