"""Word vocabulary: tokenising expressions, mapping words to ids (unknown words -> <unk>), max length 15."""
from __future__ import annotations

import re
from collections import Counter
from typing import Iterable, List, Sequence

PAD, BOS, EOS, UNK = "<pad>", "<bos>", "<eos>", "<unk>"
MAX_LEN = 15  # words per expression, as in the paper; longer ones are cut


def tokenize(text: str) -> List[str]:
    """Lower-case words; apostrophes kept inside words ("person's"), other punctuation dropped."""
    return re.findall(r"[a-z0-9]+(?:'[a-z]+)?", text.lower())


class Vocab:
    def __init__(self, words: Sequence[str]):
        self.itos = [PAD, BOS, EOS, UNK] + [w for w in words if w not in (PAD, BOS, EOS, UNK)]
        self.stoi = {w: i for i, w in enumerate(self.itos)}

    @staticmethod
    def build(texts: Iterable[str], min_count: int = 1) -> "Vocab":
        c = Counter(w for t in texts for w in tokenize(t))
        return Vocab(sorted(w for w, n in c.items() if n >= min_count))

    def __len__(self) -> int:
        return len(self.itos)

    def encode(self, text: str) -> List[int]:
        """Word ids of the first MAX_LEN words, then <eos>."""
        return [self.stoi.get(w, self.stoi[UNK]) for w in tokenize(text)[:MAX_LEN]] + [self.stoi[EOS]]

    def known_fraction(self, text: str) -> float:
        words = tokenize(text)
        return sum(w in self.stoi for w in words) / len(words) if words else 0.0

    def decode(self, ids: Iterable[int]) -> str:
        out = []
        for i in ids:
            w = self.itos[int(i)]
            if w == EOS:
                break
            if w not in (PAD, BOS):
                out.append(w)
        return " ".join(out)

    @property
    def pad(self) -> int:
        return 0

    @property
    def bos(self) -> int:
        return 1

    @property
    def eos(self) -> int:
        return 2
