"""RegionEncoder: a small CNN on a 64x64 region crop plus its geometry vector -> one feature vector per region."""
from __future__ import annotations

import torch
from torch import nn

from .region_features import GEOM_DIM


def _block(cin: int, cout: int) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(cin, cout, 3, stride=2, padding=1, bias=False), nn.BatchNorm2d(cout),
                         nn.ReLU(inplace=True))


class RegionEncoder(nn.Module):
    def __init__(self, feat_dim: int = 256):
        super().__init__()
        self.cnn = nn.Sequential(_block(3, 32), _block(32, 64), _block(64, 128), _block(128, 128),
                                 nn.AdaptiveAvgPool2d(1), nn.Flatten())          # 64x64 -> 128
        self.colour = nn.Sequential(nn.AdaptiveAvgPool2d(4), nn.Flatten())     # coarse colour layout: 3x4x4 = 48
        self.fuse = nn.Sequential(nn.Linear(128 + 48 + GEOM_DIM, feat_dim), nn.ReLU(inplace=True))
        self.feat_dim = feat_dim

    def forward(self, crops: torch.Tensor, geom: torch.Tensor) -> torch.Tensor:
        """crops (N, 3, 64, 64) in [-1, 1], geom (N, GEOM_DIM) -> (N, feat_dim)."""
        return self.fuse(torch.cat([self.cnn(crops), self.colour(crops), geom], 1))
