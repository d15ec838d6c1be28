"""The single-stage baseline method ("baseline"): every allowed region is a referent, scored by the R-LSTM against a
few randomly sampled contexts, with no first stage and no clustering; a point of comparison for the INGRESS stages."""
from __future__ import annotations

from typing import List

import numpy as np

from ..models.landmark_prior import pair_cel
from .context import Query


def single_stage(g, q: Query) -> List[int]:
    """UMD-Refexp-style baseline: every region is a referent, scored by its best of at most 9 randomly
    sampled context objects (plus the whole image); no first stage, no clustering."""
    rng = np.random.default_rng(int(g.cfg["baseline"]["seed"]))
    best = {}
    everyone = list(range(len(q.boxes)))
    for r in q.allowed:
        others = [c for c in everyone if c != r]
        ctx = list(rng.choice(others, min(len(others), int(g.cfg["baseline"]["max_contexts"])), replace=False)) \
            if others else []
        p = g._pairs(q, [r], [int(c) for c in ctx], everyone)
        best[r] = float(pair_cel(g.rlstm, g.slstm, p.cond, p.fc, p.ctxs, q.expr).min())
    return sorted(q.allowed, key=lambda r: best[r])
