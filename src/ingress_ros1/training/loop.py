"""What both training loops share: seeding, resumable checkpoints, the loss-curve picture."""
from __future__ import annotations

import random
from pathlib import Path
from typing import Any, Dict, List

import numpy as np
import torch

from ..errors import InputError


def seed_everything(seed: int) -> None:
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)


def step(model, opt, loss) -> None:
    """One optimiser step with gradient clipping (both networks train this way)."""
    opt.zero_grad()
    loss.backward()
    torch.nn.utils.clip_grad_norm_(model.parameters(), 5.0)
    opt.step()


def set_lr(opt, base: float, epoch: int, n_epochs: int, final_factor: float = 1.0, final_epochs: int = 0) -> float:
    """The learning rate of an epoch: `base`, and `base * final_factor` for the last `final_epochs` epochs of the
    run (a function of the epoch only, so a resumed run keeps the same schedule)."""
    lr = base * (final_factor if epoch >= n_epochs - final_epochs else 1.0)
    for g in opt.param_groups:
        g["lr"] = lr
    return lr


def train_seconds(history: List[Dict[str, float]], this_run: float) -> float:
    """Training time of the whole run: the per-epoch times in the history (a resumed run counts its earlier
    epochs too), or this process's time for a history without them."""
    if history and all("seconds" in h for h in history):
        return round(sum(h["seconds"] for h in history), 1)
    return round(this_run, 1)


def save_state(path: Path, model, opt, epoch: int, history: List[Dict[str, float]], extra: Dict[str, Any]) -> None:
    tmp = Path(str(path) + ".tmp")
    torch.save({"model": model.state_dict(), "opt": opt.state_dict(), "epoch": epoch, "history": history,
                "torch_rng": torch.get_rng_state(), "np_rng": np.random.get_state(), "extra": extra}, tmp)
    tmp.replace(path)


def resume_state(path: Path, model, opt, fingerprint: Dict[str, Any]):
    """(next epoch, history) from a training checkpoint, restoring model, optimiser and RNG states.

    `fingerprint` (vocabulary, settings) must match the one saved, or resuming would mix two runs."""
    if not path.exists():
        return 0, []
    st = torch.load(path, map_location="cpu", weights_only=False)
    if st["extra"].get("fingerprint") != fingerprint:
        raise InputError(f"'{path}' is the state of a different training run (data or settings changed); "
                         "delete it or pass --fresh")
    model.load_state_dict(st["model"])
    opt.load_state_dict(st["opt"])
    torch.set_rng_state(st["torch_rng"])
    np.random.set_state(st["np_rng"])
    return st["epoch"] + 1, st["history"]


def start_run(out: Path, fresh: bool, model, opt, vocab, cfg: Dict[str, Any], seed: int, data_dir: str):
    """(state path, fingerprint, next epoch, history) of a run: resumed from OUT.state unless `fresh`."""
    state = Path(str(out) + ".state")
    if fresh and state.exists():
        state.unlink()
    fingerprint = {"vocab": vocab.itos, "cfg": cfg, "seed": seed, "data": str(Path(data_dir).resolve())}
    start, history = resume_state(state, model, opt, fingerprint)
    return state, fingerprint, start, history


def plot_losses(history: List[Dict[str, float]], path: Path, title: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ep = [h["epoch"] + 1 for h in history]
    for key in ("train_loss", "val_loss"):
        ax.plot(ep, [h[key] for h in history], marker="o", label=key.replace("_", " "))
    ax.set_xlabel("epoch")
    ax.set_ylabel("loss")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
