"""The landmark prior of a (referent, context) pair: how well the S-LSTM explains the end of the expression from the
context region ("the bowl" of "the cup closest to the bowl").

Without it the R-LSTM's latent context is whichever region happens to fit best, rarely the landmark, and a wrong
referent finds a context it is "closest to" (docs/RLSTM_EXPERIMENTS.md). The S-LSTM names categories and colours
reliably, so its loss of the expression's suffixes on each context says which regions the landmark words fit.
An R-LSTM trained with landmark_prior > 0 (config/training.yaml) has the prior added to its pair losses in
training, and grounding scores its pairs the same way; the shipped R-LSTM was trained without it (weight 0)."""
from __future__ import annotations

from typing import Sequence

import numpy as np
import torch

from .caption_lstm import pad_batch
from .vocab import tokenize


@torch.no_grad()
def landmark_prior(slstm, f: torch.Tensor, expression: str) -> torch.Tensor:
    """(M,) per context feature row: the S-LSTM's lowest mean per-word loss over the expression's suffixes of at
    least two words (the whole expression excluded: it names the referent). Zero where there is no such suffix."""
    toks = tokenize(expression)
    seqs = [slstm.vocab.encode(" ".join(toks[k:])) for k in range(1, len(toks) - 1)]
    if not seqs or not len(f):
        return torch.zeros(len(f))
    inp, tgt = pad_batch(seqs, slstm.vocab.bos)
    S, M = len(seqs), len(f)
    nll = slstm.lm.nll(f.repeat_interleave(S, 0), inp.repeat(M, 1), tgt.repeat(M, 1)).view(M, S)
    return nll.min(1).values


@torch.no_grad()
def pair_cel(rlstm, slstm, cond: torch.Tensor, f_ctx: torch.Tensor, ctxs: Sequence[int], expression: str) -> torch.Tensor:
    """(P,) the loss of each pair: the R-LSTM's CEL plus its checkpoint's landmark_prior weight x the prior of the
    pair's context (computed once per distinct context; ctxs are region ids, -1 the whole image). A weight of 0
    (the shipped R-LSTM) leaves the R-LSTM's CEL as it is."""
    cel = rlstm.cel(cond, expression)
    w = float(getattr(rlstm, "landmark_prior", 0.0))
    if w <= 0 or not len(cel):
        return cel
    _, first, inv = np.unique(np.asarray(ctxs), return_index=True, return_inverse=True)
    return cel + w * landmark_prior(slstm, f_ctx[torch.from_numpy(first)], expression)[torch.from_numpy(inv.ravel())]
