"""The landmark prior of a (referent, context) pair: how well the S-LSTM explains the expression's landmark phrase
from the context region ("the bowl" of "the cup closest to the bowl").

Without it the R-LSTM's latent context is whichever region happens to fit best, rarely the landmark, and a wrong
referent finds a context it is "closest to" (docs/experiments/rlstm.md). The S-LSTM names categories and colours
reliably, so its loss of the landmark phrase on each context says which regions the landmark words fit. A landmark
phrase is the rest of the expression from a "the" that follows a relation marker ("left of", "closest to", "behind";
config/training.yaml rlstm.landmark_markers); expressions without one ("the red cup", "the leftmost mug") get no
landmark, nor do phrases that no region explains ("closest to the camera": rlstm.landmark_max_loss); their context
is the whole image, and a region as their context costs rlstm.landmark_none_penalty. An R-LSTM trained with
landmark_prior > 0 has the prior added to its pair losses in training, and grounding scores its pairs the same way;
the weight, markers, loss bound and penalty travel in its checkpoint."""
from __future__ import annotations

from typing import Dict, List, Optional, Sequence

import numpy as np
import torch

from .caption_lstm import pad_batch
from .vocab import tokenize


def landmark_phrases(expression: str, markers: Sequence[str]) -> List[str]:
    """Each tail of the expression that starts with "the" right after a marker phrase, first to last. Also "the ball"
    of "nearest to where the ball is", and "the red mug" of "on the red mug's right"."""
    toks = tokenize(expression)
    marks = [tokenize(m) for m in markers]
    out = []
    for k in range(1, len(toks) - 1):
        if toks[k] != "the":
            continue
        where = toks[k - 1] == "where"
        j = k - 1 if where else k  # the marker ends before "where"
        if any(m and toks[max(0, j - len(m)):j] == m for m in marks):
            out.append(" ".join(toks[k:-1] if where and toks[-1] == "is" else toks[k:]))
        elif toks[k - 1] == "on" and k < len(toks) - 2 and toks[-1] in ("left", "right") and toks[-2].endswith("'s"):
            out.append(" ".join(toks[k:-2] + [toks[-2][:-2]]))
    return out


def landmark_prior(slstm, f: torch.Tensor, expression: str, markers: Sequence[str], max_loss: float,
                   image_rows: Optional[torch.Tensor] = None, none_penalty: float = 0.0) -> torch.Tensor:
    """(M,) per context feature row: the S-LSTM's lowest mean per-word loss over the expression's landmark phrases.
    Without a landmark (no phrase, or even the best-fitting region's loss above max_loss > 0: the words name
    something that is not a region, "the camera", "the left edge"), `none_penalty` for every row that is a region
    and 0 for the whole image (`image_rows`, a bool mask)."""
    return landmark_priors(slstm, f, [expression], markers, max_loss, image_rows, none_penalty)[0]


@torch.no_grad()
def landmark_priors(slstm, f: torch.Tensor, expressions: Sequence[str], markers: Sequence[str], max_loss: float,
                    image_rows: Optional[torch.Tensor] = None, none_penalty: float = 0.0,
                    fits: Optional[Dict[str, torch.Tensor]] = None) -> List[torch.Tensor]:
    """landmark_prior of each expression, the landmark phrases of all of them scored in one padded S-LSTM pass; with
    `fits`, each phrase's mean per-word loss on every row of `f` is also put there (the spatial check reads it)."""
    phrases = [landmark_phrases(e, markers) for e in expressions]
    flat = [p for ps in phrases for p in ps]
    none = torch.full((len(f),), float(none_penalty))
    none = none.masked_fill(image_rows, 0.0) if image_rows is not None else none
    out = [none.clone() for _ in expressions]
    if flat and len(f):
        inp, tgt = (x.to(f.device) for x in pad_batch([slstm.vocab.encode(p) for p in flat], slstm.vocab.bos))
        S, M = len(flat), len(f)
        loss = slstm.lm.score(f.repeat_interleave(S, 0), inp.repeat(M, 1), tgt.repeat(M, 1)).view(M, S)
        loss = loss.cpu()  # scores on the CPU, whichever device the networks run on (models/device.py)
        if fits is not None:
            fits.update((p, loss[:, k]) for k, p in enumerate(flat))
        k = 0
        for i, ps in enumerate(phrases):
            if ps:
                prior = loss[:, k:k + len(ps)].min(1).values
                if max_loss <= 0 or float(prior.min()) <= max_loss:
                    out[i] = prior
            k += len(ps)
    return out


def model_prior(rlstm, slstm, f: torch.Tensor, expression: str, image_rows: torch.Tensor) -> torch.Tensor:
    """landmark_prior with the markers, loss bound and no-landmark penalty that `rlstm` was trained with."""
    return model_priors(rlstm, slstm, f, [expression], image_rows)[0]


def model_priors(rlstm, slstm, f: torch.Tensor, expressions: Sequence[str], image_rows: torch.Tensor,
                 fits: Optional[Dict[str, torch.Tensor]] = None) -> List[torch.Tensor]:
    """model_prior of each expression, in one S-LSTM pass (`fits`: as landmark_priors)."""
    return landmark_priors(slstm, f, expressions, rlstm.landmark_markers, float(rlstm.landmark_max_loss), image_rows,
                           float(rlstm.landmark_none_penalty), fits)


@torch.no_grad()
def pair_cel(rlstm, slstm, cond: torch.Tensor, f_ctx: torch.Tensor, ctxs: Sequence[int], expression: str,
             prior: Optional[torch.Tensor] = None) -> torch.Tensor:
    """(P,) the loss of each pair: the R-LSTM's CEL plus its checkpoint's landmark_prior weight x the prior of the
    pair's context (`prior`, (P,), where the caller has it already; else computed once per distinct context; ctxs
    are region ids, -1 the whole image). A weight of 0 (R-LSTMs trained without the prior) leaves the R-LSTM's CEL
    as it is."""
    cel = rlstm.cel(cond, expression)
    w = float(rlstm.landmark_prior)
    if w <= 0 or not len(cel):
        return cel
    if prior is None:
        uniq, first, inv = np.unique(np.asarray(ctxs), return_index=True, return_inverse=True)
        prior = model_prior(rlstm, slstm, f_ctx[torch.from_numpy(first)], expression, torch.from_numpy(uniq < 0))
        prior = prior[torch.from_numpy(inv.ravel())]
    return cel + w * prior


def likely_landmarks(ctx_set: List[int], prior: Optional[torch.Tensor], margin: float) -> List[int]:
    """The contexts whose landmark prior is within `margin` of the best one's (0 = all). A pair's loss carries
    its context's prior times the R-LSTM's weight, so a context far behind on it cannot make a pair win."""
    if prior is None or margin <= 0 or len(ctx_set) <= 1:
        return ctx_set
    best = float(prior[ctx_set].min())
    return [c for c in ctx_set if float(prior[c]) <= best + margin]
