"""Object-specific questions (paper III-D): "Do you mean <S-LSTM caption>?" when that caption is informative
(mean METEOR against the other candidates' captions < 0.25), else a relational caption from the R-LSTM."""
from __future__ import annotations

from typing import Callable, Dict, List, Tuple

import numpy as np

from .meteor import meteor


def informativeness(captions: List[str]) -> np.ndarray:
    """Mean METEOR of each caption against all the others (lower = more informative)."""
    n = len(captions)
    if n < 2:
        return np.zeros(n)
    return np.array([np.mean([meteor(captions[i], captions[j]) for j in range(n) if j != i]) for i in range(n)])


def ask_words(candidates: List[int], self_captions: List[str], relational_caption: Callable[[int], str],
              cfg: Dict) -> Tuple[str, int, str]:
    """(the object's words for the question, the candidate they are about, "self" or "relational") for candidates
    ordered best first."""
    info = informativeness(self_captions)
    k = int(np.argmin(info))
    if info[k] < cfg["informative_meteor"]:
        return self_captions[k], candidates[k], "self"
    top = candidates[0]
    return relational_caption(top), top, "relational"


def ask(candidates: List[int], self_captions: List[str], relational_caption: Callable[[int], str],
        cfg: Dict) -> Tuple[str, int, str]:
    """(question, the candidate it is about, "self" or "relational"): ask_words in the question template."""
    words, idx, kind = ask_words(candidates, self_captions, relational_caption, cfg)
    return cfg["template"].format(words), idx, kind
