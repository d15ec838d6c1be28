"""K-means (K = 2) on normalised (CEL, METEOR): which regions (or pairs) are relevant to the expression."""
from __future__ import annotations

from typing import List

import numpy as np
from sklearn.cluster import KMeans


def score(cel: np.ndarray, meteor: np.ndarray, cel_scale: float, meteor_weight: float) -> np.ndarray:
    """One number per item, higher = better fit: -CEL/scale + w * METEOR."""
    return -np.asarray(cel) / cel_scale + meteor_weight * np.asarray(meteor)


def relevant(cel: np.ndarray, meteor: np.ndarray, cel_scale: float, meteor_weight: float, min_gap: float) -> List[int]:
    """Indices in the better of two K-means clusters, best first; all items when the clusters are too close."""
    cel, meteor = np.asarray(cel, float), np.asarray(meteor, float)
    s = score(cel, meteor, cel_scale, meteor_weight)
    order = list(np.argsort(-s, kind="stable"))
    if len(cel) <= 1:
        return order
    X = np.stack([cel / cel_scale, meteor_weight * meteor], 1)
    if np.ptp(X, axis=0).max() < 1e-9:
        return order
    km = KMeans(n_clusters=2, n_init=4, random_state=0).fit(X)
    c = km.cluster_centers_
    if np.linalg.norm(c[0] - c[1]) < min_gap:
        return order
    good = int(np.argmax(-c[:, 0] + c[:, 1]))
    return [i for i in order if km.labels_[i] == good]
