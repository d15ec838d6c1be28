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


def relational_caption(g, q, r: int) -> str:
    """The paper rule's R-LSTM caption of candidate r for the question (g a Grounder, q its Query): of its captions
    against each other candidate and the whole image, the first that names the object as the S-LSTM does (same
    noun); else the S-LSTM caption."""
    others = [c for c in q.ranked if c != r]
    cond = g._pairs(q, [r], others, q.ranked).cond
    caps = g.rlstm.captions(cond, g.cfg["questions"]["beam"])
    own = g.slstm.captions(q.feats[[r]], g.cfg["questions"]["beam"])[0]
    noun = own.split()[-1] if own.split() else ""
    order = np.argsort(g.rlstm.cel(cond, own).numpy())  # contexts that best fit this object first
    for k in order:
        if noun and noun in caps[k].split() and caps[k] != own:
            return caps[k]
    return own
