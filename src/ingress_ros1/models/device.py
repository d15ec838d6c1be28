"""Where the networks run: `device: auto | cpu | cuda` (config/grounding.yaml); auto = CUDA when torch sees a GPU.
The models take inputs on any device and give their scores back on the CPU, so callers stay in numpy."""
from __future__ import annotations

import torch

from ..errors import InputError

CHOICES = ("auto", "cpu", "cuda")


def resolve(name: str) -> torch.device:
    """The torch device for a config value; cuda without a GPU torch can use is an InputError, never a quiet CPU."""
    if name not in CHOICES:
        raise InputError(f"device must be one of {', '.join(CHOICES)}, got {name!r}")
    if name == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if name == "cuda" and not torch.cuda.is_available():
        raise InputError("device is cuda but torch sees no CUDA device (torch.cuda.is_available() is false)")
    return torch.device(name)


def of(module: torch.nn.Module) -> torch.device:
    """The device a module's parameters are on."""
    return next(module.parameters()).device
