"""Trains the R-LSTM on relational expressions with UMD Refexp's MIL negative-bag-margin loss.

The context object is latent: an expression's positive bag is every (target, Rc) pair, Rc any other region
or the whole image, scored by its best pair; each negative bag is the same expression against another
referred region. Loss = NLL(best positive pair) + w * mean(relu(margin + NLL(pos) - NLL(best pair of neg))).
With landmark_prior > 0 a pair's loss also adds that weight x the S-LSTM's landmark prior of its context
(models/landmark_prior.py), so that the best pair of a bag has a context that fits the expression's landmark phrase."""
from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
import time
from pathlib import Path
from typing import Dict, List, Optional

import numpy as np
import torch
from tqdm import tqdm

from ..models import checkpoint
from ..models.caption_lstm import pad_batch
from ..models.features import encode
from ..models.landmark_prior import model_prior
from ..models.pair_features import pair_features
from ..models.rlstm import RLSTM
from ..models.vocab import Vocab
from . import loop
from .regions import ImageRegions, RegionSet, load, oracle_set


@dataclass
class Bags:
    """All pairs of a batch: referent / context region ids (dataset-wide; context -1 - i = image i), and slices."""
    f_ref: torch.Tensor
    f_ctx: torch.Tensor
    spatial: torch.Tensor
    item: np.ndarray  # which expression each pair belongs to
    referent: np.ndarray  # 0 = the target, k > 0 = k-th negative
    prior: Optional[torch.Tensor] = None  # per pair: the S-LSTM's landmark-phrase loss on its context (landmark prior)


def referents(im: ImageRegions, rec, k: int, rng: np.random.Generator) -> List[int]:
    """The target, then k negative referents: the other members of its description pool first (the distractors
    the expression must rule out), then any other region."""
    pool = [i for i in oracle_set(im, rec) if i != rec.target]
    other = [i for i in range(len(im.boxes)) if i != rec.target and i not in pool]
    rng.shuffle(pool)
    rng.shuffle(other)
    return [rec.target] + (pool + other)[:k]


def build_bags(rs: RegionSet, feats: torch.Tensor, whole: torch.Tensor, items, cfg, rng, augment: bool,
               prior=None, prior_cache: Optional[Dict] = None) -> Bags:
    f_ref, f_ctx, sp, item_of, ref_of, pri = [], [], [], [], [], []
    for j, (ii, rec) in enumerate(items):
        im = rs.images[ii]
        n = len(im.boxes)
        rel = oracle_set(im, rec)
        if augment and n > len(rel) and rng.random() < cfg["extra_set_prob"]:
            rel = rel + [int(rng.choice([i for i in range(n) if i not in rel]))]
        refs, ctxs, rid = [], [], []
        for k, r in enumerate(referents(im, rec, cfg["negatives"], rng)):
            cs = [c for c in range(n) if c != r] + [-1]
            refs += [r] * len(cs)
            ctxs += cs
            rid += [k] * len(cs)
        g = rs.geom[im.first:im.first + n]
        sp.append(pair_features(im.boxes, g, refs, ctxs, rel, im.width, im.height))
        fr = feats[im.first + np.array(refs)]
        ctx_idx = np.array(ctxs)
        fc = feats[im.first + np.maximum(ctx_idx, 0)].clone()
        fc[ctx_idx < 0] = whole[ii]
        f_ref.append(fr)
        f_ctx.append(fc)
        item_of += [j] * len(refs)
        ref_of += rid
        if prior is not None:
            key = (ii, rec.id)
            if key not in prior_cache:
                prior_cache[key] = prior(torch.cat([feats[im.first:im.first + n], whole[ii:ii + 1]]), rec.expression,
                                         torch.arange(n + 1) == n)
            pri.append(prior_cache[key][np.where(ctx_idx < 0, n, ctx_idx)])
    return Bags(torch.cat(f_ref), torch.cat(f_ctx), torch.from_numpy(np.concatenate(sp)), np.array(item_of),
                np.array(ref_of), torch.cat(pri) if pri else None)


def mil_loss(nll: torch.Tensor, bags: Bags, n_items: int, margin: float, neg_weight: float) -> torch.Tensor:
    """Generation loss of each positive bag's best pair plus the negative-bag margin term, averaged over items."""
    losses = []
    for j in range(n_items):
        sel = bags.item == j
        l, ref = nll[torch.from_numpy(sel)], bags.referent[sel]
        pos = l[torch.from_numpy(ref == 0)].min()
        negs = torch.stack([l[torch.from_numpy(ref == k)].min() for k in np.unique(ref[ref > 0])]) \
            if (ref > 0).any() else None
        losses.append(pos + (neg_weight * torch.relu(margin + pos - negs).mean() if negs is not None else 0.0))
    return torch.stack(losses).mean()


def relational_items(rs: RegionSet):
    return [(ii, r) for ii, im in enumerate(rs.images) for r in im.records if r.kind == "relational"]


def sampling_weights(rs: RegionSet, items, balance: float) -> np.ndarray:
    """Per-item sampling probabilities: a relation with n expressions gets n^(1 - balance) of the mass (0 = as in
    the data, 1 = every relation alike). Without relation notes (RefCOCO) every item weighs the same."""
    rel = [rs.images[ii].notes.get(r.id, {}).get("relation") for ii, r in items]
    counts = Counter(rel)
    w = np.array([counts[x] ** -balance for x in rel], float)
    return w / w.sum()


def _epoch(model: RLSTM, rs, feats, whole, items, cfg, rng, opt=None, progress=True, desc="", weights=None,
           slstm=None, prior_cache=None) -> float:
    """One epoch: `items_per_epoch` expressions drawn by `weights` when training, all of them when validating."""
    n_draw = min(cfg["items_per_epoch"], len(items))
    order = rng.choice(len(items), size=n_draw, replace=False, p=weights) if opt else np.arange(len(items))
    model.train(opt is not None)
    total, n = 0.0, 0
    bar = tqdm(range(0, len(order), cfg["batch"]), desc=desc, disable=not progress, unit="batch", leave=False)
    prior = (lambda f, e, im: model_prior(model, slstm, f, e, im)) if slstm is not None else None
    for s in bar:
        chunk = [items[i] for i in order[s:s + cfg["batch"]]]
        bags = build_bags(rs, feats, whole, chunk, cfg, rng, augment=opt is not None, prior=prior,
                          prior_cache=prior_cache)
        enc = [model.vocab.encode(rec.expression) for _, rec in chunk]
        inp, tgt = pad_batch(enc, model.vocab.bos)
        with torch.set_grad_enabled(opt is not None):
            cond = model.condition(bags.f_ref, bags.f_ctx, bags.spatial)
            nll = model.lm.nll(cond, inp[bags.item], tgt[bags.item])
            if bags.prior is not None:
                nll = nll + model.landmark_prior * bags.prior
            loss = mil_loss(nll, bags, len(chunk), cfg["margin"], cfg["neg_weight"])
        if opt:
            loop.step(model, opt, loss)
        total += loss.item() * len(chunk)
        n += len(chunk)
        bar.set_postfix(loss=f"{total / n:.3f}")
    return total / max(n, 1)


def region_features(slstm, rs: RegionSet):
    return encode(slstm.encoder, rs.crops, rs.geom), encode(slstm.encoder, rs.whole, rs.whole_geom)


def train(data_dir: str, out: Path, slstm_path: Path, cfg: Dict, seed: int, progress: bool = True,
          epochs: Optional[int] = None, max_images: Optional[int] = None, fresh: bool = False) -> Dict:
    loop.seed_everything(seed)
    rng = np.random.default_rng(seed)
    slstm, _ = checkpoint.load(slstm_path, "slstm")
    train_rs, val_rs = (load(data_dir, [s], progress=progress, mask_height_m=slstm.mask_height_m)
                        for s in ("train", "val"))
    if max_images:
        train_rs.images = train_rs.images[:max_images]
    items, val_items = relational_items(train_rs), relational_items(val_rs)
    feats, whole = region_features(slstm, train_rs)
    vfeats, vwhole = region_features(slstm, val_rs)
    vocab = Vocab.build([r.expression for _, r in items])
    model = RLSTM(vocab, slstm.encoder.feat_dim, cfg["cond_dim"], cfg["hidden"], cfg["spatial_hidden"],
                  cfg["landmark_prior"], cfg["landmark_markers"], cfg["landmark_max_loss"],
                  cfg["landmark_none_penalty"], bool(cfg["cond_skip"]))
    if cfg["optimizer"] == "sgd":  # the paper's choice
        opt = torch.optim.SGD(model.parameters(), lr=cfg["sgd_lr"], momentum=cfg["momentum"])
    else:
        opt = torch.optim.Adam(model.parameters(), lr=cfg["lr"])
    state, fingerprint, start, history = loop.start_run(out, fresh, model, opt, vocab, cfg, seed, data_dir)
    n_epochs = epochs or cfg["epochs"]
    weights = sampling_weights(train_rs, items, cfg["relation_balance"])
    t_start = time.time()
    train_cache, val_cache = {}, {}
    for ep in range(start, n_epochs):
        loop.set_lr(opt, cfg["sgd_lr"] if cfg["optimizer"] == "sgd" else cfg["lr"], ep, n_epochs,
                    cfg["lr_final_factor"], cfg["lr_final_epochs"])
        t_ep = time.time()
        use = slstm if model.landmark_prior > 0 else None
        tl = _epoch(model, train_rs, feats, whole, items, cfg, rng, opt, progress, f"R-LSTM epoch {ep + 1}/{n_epochs}",
                    weights, use, train_cache)
        vl = _epoch(model, val_rs, vfeats, vwhole, val_items, cfg, np.random.default_rng(0), None, progress,
                    "validation", None, use, val_cache) \
            if val_items else float("nan")
        history.append({"epoch": ep, "train_loss": tl, "val_loss": vl, "seconds": round(time.time() - t_ep, 1)})
        print(f"R-LSTM epoch {ep + 1}/{n_epochs}: train loss {tl:.4f}, val loss {vl:.4f}", flush=True)
        loop.save_state(state, model, opt, ep, history, {"fingerprint": fingerprint})
    extra = {"arch": {"feat_dim": slstm.encoder.feat_dim, "cond_dim": cfg["cond_dim"], "hidden": cfg["hidden"],
                      "spatial_hidden": cfg["spatial_hidden"], "landmark_prior": float(model.landmark_prior),
                      "landmark_markers": list(model.landmark_markers),
                      "landmark_max_loss": float(model.landmark_max_loss),
                      "landmark_none_penalty": float(model.landmark_none_penalty),
                      "cond_skip": model.lm.skip is not None},
             "history": history, "train_examples": len(items), "vocab_size": len(vocab), "seed": seed,
             "train_seconds": loop.train_seconds(history, time.time() - t_start),
             "slstm_hash": checkpoint.file_hash(slstm_path)}
    checkpoint.save(out, model, "rlstm", extra)
    loop.plot_losses(history, out.with_suffix(".png"), "R-LSTM (MIL negative-bag margin)")
    return extra
