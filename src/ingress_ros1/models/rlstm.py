"""R-LSTM: generates a relational expression for a (referred region, context region or whole image) pair."""
from __future__ import annotations

from typing import List, Sequence

import torch
from torch import nn

from .caption_lstm import CaptionLSTM
from .pair_features import SPATIAL_DIM
from .vocab import Vocab


class RLSTM(nn.Module):
    def __init__(self, vocab: Vocab, feat_dim: int = 256, cond_dim: int = 256, hidden: int = 256,
                 spatial_hidden: int = 0, landmark_prior: float = 0.0, landmark_markers: Sequence[str] = (),
                 landmark_max_loss: float = 0.0, landmark_none_penalty: float = 0.0, cond_skip: bool = False):
        super().__init__()
        self.vocab = vocab
        self.landmark_prior = landmark_prior  # weight of the S-LSTM landmark prior in a pair's loss (landmark_prior.py)
        self.landmark_markers = tuple(landmark_markers)  # relation words before a landmark phrase
        self.landmark_max_loss = landmark_max_loss  # a landmark phrase no region explains below this gets no prior
        self.landmark_none_penalty = landmark_none_penalty  # without a landmark, a region context costs this
        # spatial_hidden > 0: the spatial features get their own layer before they meet the region features
        self.spatial = nn.Sequential(nn.Linear(SPATIAL_DIM, spatial_hidden), nn.ReLU(inplace=True)) \
            if spatial_hidden else nn.Identity()
        sp_out = spatial_hidden or SPATIAL_DIM
        self.cond = nn.Sequential(nn.Linear(2 * feat_dim + sp_out, cond_dim), nn.ReLU(inplace=True),
                                  nn.Linear(cond_dim, cond_dim), nn.ReLU(inplace=True))
        self.lm = CaptionLSTM(len(vocab), cond_dim, hidden=hidden, cond_skip=cond_skip)

    def condition(self, f_ref: torch.Tensor, f_ctx: torch.Tensor, spatial: torch.Tensor) -> torch.Tensor:
        """Region features of R and Rc (S-LSTM's encoder) + pair spatial features -> the LSTM's conditioning."""
        return self.cond(torch.cat([f_ref, f_ctx, self.spatial(spatial.to(f_ref.device))], 1))

    def cel(self, cond: torch.Tensor, expression: str) -> torch.Tensor:
        """Average cross-entropy of one expression for every pair: (P,) on the CPU, one batched forward pass."""
        return self.lm.expression_cel(cond, self.vocab.encode(expression), self.vocab.bos).cpu()

    def cels(self, cond: torch.Tensor, expressions: Sequence[str], which: Sequence[int]) -> torch.Tensor:
        """Average cross-entropy of expressions[which[i]] for pair i: (len(which),) on the CPU, one padded pass."""
        return self.lm.expressions_cel(cond, [self.vocab.encode(e) for e in expressions], which, self.vocab.bos).cpu()

    def captions(self, cond: torch.Tensor, beam: int = 1) -> List[str]:
        return self.lm.describe(cond, self.vocab, beam)
