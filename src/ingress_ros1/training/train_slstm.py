"""Trains the S-LSTM (region encoder + LSTM) on region descriptions and self-referential expressions."""
from __future__ import annotations

import time
from pathlib import Path
from typing import Dict, List, Optional, Tuple

import numpy as np
import torch
from tqdm import tqdm

from ..models import checkpoint
from ..models.caption_lstm import pad_batch
from ..models.region_features import normalise_crops
from ..models.slstm import SLSTM
from ..models.vocab import Vocab
from . import augment, loop, region_captions
from .regions import RegionSet, load


def examples(rs: RegionSet, rng: np.random.Generator, variants: int) -> List[Tuple[int, List[str]]]:
    """Per region: its texts (canonical + paraphrased descriptions, and the 'self' expressions naming it)."""
    texts: Dict[int, List[str]] = {}
    for im in rs.images:
        if im.truth:
            for i in range(len(im.boxes)):
                texts[im.first + i] = [region_captions.canonical(i, im.truth)] + \
                    region_captions.variants(i, im.truth, rng, variants)
        for r in im.records:
            if r.kind in (None, "self"):
                texts.setdefault(im.first + r.target, []).append(r.expression)
    return sorted(texts.items())


def batch_inputs(rs: RegionSet, idx: np.ndarray, rng, aug: Optional[Dict] = None, depth_dropout: float = 0.0):
    """(crops, geometry) tensors of regions `idx`; with `aug` (training steps only) the crops augmented per sample
    (augment.py) and a `depth_dropout` share of the samples without depth features."""
    c = torch.from_numpy(normalise_crops(rs.crops[idx]))
    if aug is not None:
        c = augment.apply(c, rng, aug)
    g = rs.geom[idx].copy()
    if depth_dropout:
        g[rng.random(len(g)) < depth_dropout, 5:] = 0
    return c, torch.from_numpy(g)


def _epoch_loss(model: SLSTM, rs: RegionSet, ex, cfg, rng, opt=None, progress=True, desc="") -> float:
    """One pass over the regions; the CNN runs once per region, the LSTM once per (region, text)."""
    order = rng.permutation(len(ex)) if opt else np.arange(len(ex))
    total, n = 0.0, 0
    model.train(opt is not None)
    bar = tqdm(range(0, len(ex), cfg["batch"]), desc=desc, disable=not progress, unit="batch", leave=False)
    for s in bar:
        chunk = [ex[i] for i in order[s:s + cfg["batch"]]]
        idx = np.array([r for r, _ in chunk])
        crops, geom = batch_inputs(rs, idx, rng, cfg["augment"] if opt else None, cfg["depth_dropout"] if opt else 0)
        owner = torch.tensor([k for k, (_, texts) in enumerate(chunk) for _ in texts])
        inp, tgt = pad_batch([model.vocab.encode(t) for _, texts in chunk for t in texts], model.vocab.bos)
        with torch.set_grad_enabled(opt is not None):
            loss = model.lm.nll(model.features(crops, geom)[owner], inp, tgt).mean()
        if opt:
            loop.step(model, opt, loss)
        total += loss.item() * len(owner)
        n += len(owner)
        bar.set_postfix(loss=f"{total / n:.3f}")
    return total / max(n, 1)


def train(data_dir: str, out: Path, cfg: Dict, seed: int, progress: bool = True, epochs: int = None,
          max_images: int = None, fresh: bool = False) -> Dict:
    loop.seed_everything(seed)
    rng = np.random.default_rng(seed)
    train_rs = load(data_dir, ["train"], progress=progress, mask_height_m=cfg["mask_height_m"])
    val_rs = load(data_dir, ["val"], progress=progress, mask_height_m=cfg["mask_height_m"])
    if max_images:
        train_rs.images = train_rs.images[:max_images]
    ex = examples(train_rs, rng, cfg["variants_per_region"])
    val_ex = examples(val_rs, np.random.default_rng(0), 1)
    vocab = Vocab.build([t for _, texts in ex for t in texts])
    model = SLSTM(vocab, cfg["feat_dim"], cfg["hidden"], cfg["mask_height_m"])
    opt = torch.optim.Adam(model.parameters(), lr=cfg["lr"], weight_decay=cfg["weight_decay"])
    state, fingerprint, start, history = loop.start_run(out, fresh, model, opt, vocab, cfg, seed, data_dir)
    n_epochs = epochs or cfg["epochs"]
    t_start = time.time()
    for ep in range(start, n_epochs):
        ex = examples(train_rs, rng, cfg["variants_per_region"])  # fresh paraphrases each epoch
        loop.set_lr(opt, cfg["lr"], ep, n_epochs, cfg["lr_final_factor"], cfg["lr_final_epochs"])
        t_ep = time.time()
        tl = _epoch_loss(model, train_rs, ex, cfg, rng, opt, progress, f"S-LSTM epoch {ep + 1}/{n_epochs}")
        vl = _epoch_loss(model, val_rs, val_ex, cfg, rng, None, progress, "validation") if val_ex else float("nan")
        history.append({"epoch": ep, "train_loss": tl, "val_loss": vl, "seconds": round(time.time() - t_ep, 1)})
        print(f"S-LSTM epoch {ep + 1}/{n_epochs}: train loss {tl:.4f}, val loss {vl:.4f}", flush=True)
        loop.save_state(state, model, opt, ep, history, {"fingerprint": fingerprint})
    arch = {"feat_dim": cfg["feat_dim"], "hidden": cfg["hidden"], "mask_height_m": cfg["mask_height_m"]}
    extra = {"arch": arch, "history": history, "train_regions": len(ex), "vocab_size": len(vocab), "seed": seed,
             "train_seconds": loop.train_seconds(history, time.time() - t_start)}
    checkpoint.save(out, model, "slstm", extra)
    loop.plot_losses(history, out.with_suffix(".png"), "S-LSTM")
    return extra
