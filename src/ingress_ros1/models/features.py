"""Running the S-LSTM's region encoder over crops in fixed-size batches (one forward pass per batch, no grad)."""
from __future__ import annotations

import numpy as np
import torch

from .region_features import normalise_crops


@torch.no_grad()
def encode(encoder: torch.nn.Module, crops: np.ndarray, geom: np.ndarray, batch: int = 512) -> torch.Tensor:
    encoder.eval()
    dev = next(encoder.parameters()).device
    out = [encoder(torch.from_numpy(normalise_crops(crops[s:s + batch])).to(dev),
                   torch.from_numpy(geom[s:s + batch]).to(dev)) for s in range(0, len(crops), batch)]
    return torch.cat(out) if out else torch.zeros((0, encoder.feat_dim))
