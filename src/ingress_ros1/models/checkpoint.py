"""Saving and loading trained networks with their vocabulary and settings, in one small .pt file each."""
from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Any, Dict, Tuple

import torch

from ..errors import InputError
from .rlstm import RLSTM
from .slstm import SLSTM
from .vocab import Vocab


def save(path: Path, model: torch.nn.Module, kind: str, extra: Dict[str, Any]) -> None:
    tmp = Path(str(path) + ".tmp")
    torch.save({"kind": kind, "vocab": model.vocab.itos[4:], "state": model.state_dict(), "extra": extra}, tmp)
    tmp.replace(path)


def load(path: Path, kind: str) -> Tuple[torch.nn.Module, Dict[str, Any]]:
    """A model in eval mode and the `extra` dict it was saved with (settings, metrics, data hash)."""
    p = Path(path)
    if not p.exists():
        raise InputError(f"model file '{path}' not found (shipped models are in models/; `make models` rebuilds them)")
    ck = torch.load(p, map_location="cpu", weights_only=False)
    if ck.get("kind") != kind:
        raise InputError(f"'{path}' holds a {ck.get('kind')} model, not {kind}")
    vocab = Vocab(ck["vocab"])
    model = (SLSTM if kind == "slstm" else RLSTM)(vocab, **ck["extra"].get("arch", {}))
    model.load_state_dict(ck["state"])
    model.eval()
    return model, ck["extra"]


def file_hash(path: Path) -> str:
    return hashlib.sha1(Path(path).read_bytes()).hexdigest()[:12]
