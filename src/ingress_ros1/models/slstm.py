"""S-LSTM: generates a self-referential description of one image region (category, colour, size, label)."""
from __future__ import annotations

from typing import List, Sequence

import torch
from torch import nn

from .caption_lstm import CaptionLSTM
from .encoder import RegionEncoder
from .vocab import Vocab


class SLSTM(nn.Module):
    def __init__(self, vocab: Vocab, feat_dim: int = 256, hidden: int = 256, mask_height_m: float = 0.0):
        super().__init__()
        self.vocab = vocab
        self.mask_height_m = mask_height_m  # crops' table greyed from depth (crop_mask.py); 0 = not
        self.encoder = RegionEncoder(feat_dim)
        self.lm = CaptionLSTM(len(vocab), feat_dim, hidden=hidden)

    def features(self, crops: torch.Tensor, geom: torch.Tensor) -> torch.Tensor:
        """Region features, on the network's device (the inputs may come from the CPU)."""
        dev = self.lm.out.weight.device
        return self.encoder(crops.to(dev), geom.to(dev))

    def cel(self, feats: torch.Tensor, expression: str) -> torch.Tensor:
        """Average cross-entropy of one expression against every region: (N,) on the CPU, one batched pass."""
        return self.lm.expression_cel(feats, self.vocab.encode(expression), self.vocab.bos).cpu()

    def cels(self, feats: torch.Tensor, expressions: Sequence[str], which: Sequence[int]) -> torch.Tensor:
        """Average cross-entropy of expressions[which[i]] for region i: (len(which),) on the CPU, one padded pass."""
        return self.lm.expressions_cel(feats, [self.vocab.encode(e) for e in expressions], which, self.vocab.bos).cpu()

    def continuation_losses(self, feats: torch.Tensor, prefixes: Sequence[str], conts: Sequence[str],
                            which: Sequence[int]) -> torch.Tensor:
        """Total cross-entropy of conts[j] (words to the end) said after prefixes[which[j]] by region which[j]:
        (len(conts),) on the CPU; CaptionLSTM.continuation_losses."""
        v = self.vocab
        return self.lm.continuation_losses(feats, [v.encode(p)[:-1] for p in prefixes], [v.encode(c) for c in conts],
                                           which, v.bos).cpu()

    def captions(self, feats: torch.Tensor, beam: int = 1) -> List[str]:
        return self.lm.describe(feats, self.vocab, beam)
