"""CaptionLSTM: an LSTM language model conditioned on one vector per sample; the generator inside S- and R-LSTM.

Scoring (teacher forcing) gives the per-word probability sequence S_i and the average cross-entropy of an
expression; decoding gives the most likely expression (greedy or beam)."""
from __future__ import annotations

from typing import List, Sequence, Tuple

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

from .vocab import MAX_LEN


class CaptionLSTM(nn.Module):
    def __init__(self, vocab_size: int, cond_dim: int, emb: int = 128, hidden: int = 256, cond_skip: bool = False):
        super().__init__()
        # cond_skip: the conditioning also adds to the word logits directly, so a word that one input decides
        # ("left" vs "right" from the referent's rank) need not be carried through the LSTM state
        self.skip = nn.Linear(cond_dim, vocab_size) if cond_skip else None
        self.embed = nn.Embedding(vocab_size, emb, padding_idx=0)
        self.init_h = nn.Linear(cond_dim, hidden)
        self.init_c = nn.Linear(cond_dim, hidden)
        self.lstm = nn.LSTM(emb + cond_dim, hidden, batch_first=True)
        self.drop = nn.Dropout(0.2)
        self.out = nn.Linear(hidden, vocab_size)

    def _state(self, cond: torch.Tensor):
        return torch.tanh(self.init_h(cond))[None], torch.tanh(self.init_c(cond))[None]

    def logits(self, cond: torch.Tensor, tokens: torch.Tensor) -> torch.Tensor:
        """cond (B, C), tokens (B, T) starting with <bos> -> logits (B, T, V) predicting tokens[:, 1:] and <eos>."""
        x = torch.cat([self.embed(tokens), cond[:, None].expand(-1, tokens.shape[1], -1)], 2)
        h, _ = self.lstm(self.drop(x), self._state(cond))
        return self._words(self.drop(h), cond[:, None])

    def _words(self, h: torch.Tensor, cond: torch.Tensor) -> torch.Tensor:
        """Word logits from LSTM outputs h (B, T, H) and the conditioning (B, 1, C)."""
        return self.out(h) if self.skip is None else self.out(h) + self.skip(cond)

    def nll(self, cond: torch.Tensor, inputs: torch.Tensor, targets: torch.Tensor) -> torch.Tensor:
        """Mean cross-entropy per sample over its non-pad target words: (B,). This is the paper's CEL."""
        lg = self.logits(cond, inputs)
        ce = F.cross_entropy(lg.transpose(1, 2), targets, ignore_index=0, reduction="none")
        mask = (targets != 0).float()
        return (ce * mask).sum(1) / mask.sum(1).clamp(min=1)

    @torch.no_grad()
    def score(self, cond: torch.Tensor, inputs: torch.Tensor, targets: torch.Tensor) -> torch.Tensor:
        """nll for inference: the same CEL (to float rounding) with the conditioning's and each word's share of the
        gates computed once, as in greedy, so a step is a lookup plus h @ W_hh instead of a pass over [word; cond]."""
        if self.training:  # dropout: the module's own path
            return self.nll(cond, inputs, targets)
        gates, emb_gates, words = self._constant_parts(cond)
        h, c = (s[0] for s in self._state(cond))
        w_hh, hs = self.lstm.weight_hh_l0.T, []
        for t in range(inputs.shape[1]):
            h, c = _cell(gates + emb_gates[inputs[:, t]] + h @ w_hh, c)
            hs.append(h)
        lg = torch.stack(hs, 1) @ self.out.weight.T + words[:, None]
        ce = F.cross_entropy(lg.transpose(1, 2), targets, ignore_index=0, reduction="none")
        mask = (targets != 0).float()
        return (ce * mask).sum(1) / mask.sum(1).clamp(min=1)

    def word_probs(self, cond: torch.Tensor, inputs: torch.Tensor) -> torch.Tensor:
        """The sequence of word-probability vectors S_i: (B, T, V)."""
        return torch.softmax(self.logits(cond, inputs), -1)

    def expression_cel(self, cond: torch.Tensor, ids: List[int], bos: int) -> torch.Tensor:
        """CEL of one encoded expression against every conditioning row: (B,), one batched pass."""
        inp, tgt = (x.to(cond.device) for x in pad_batch([ids], bos))
        n = cond.shape[0]
        return self.score(cond, inp.expand(n, -1), tgt.expand(n, -1))

    def expressions_cel(self, cond: torch.Tensor, seqs: Sequence[List[int]], which: Sequence[int],
                        bos: int) -> torch.Tensor:
        """CEL of several encoded expressions, row i of `cond` against seqs[which[i]]: (B,), one padded batched
        pass (padding after an expression's end changes none of its words' losses)."""
        inp, tgt = (x.to(cond.device) for x in pad_batch(seqs, bos))
        w = torch.as_tensor(np.asarray(which, np.int64), device=cond.device)
        return self.score(cond, inp[w], tgt[w])

    @torch.no_grad()
    def continuation_losses(self, cond: torch.Tensor, prefixes: Sequence[List[int]], conts: Sequence[List[int]],
                            which: Sequence[int], bos: int) -> torch.Tensor:
        """Total cross-entropy of each continuation conts[j] (ids ending in <eos>) said after prefixes[which[j]] (ids,
        no <bos>) by conditioning row which[j]: (len(conts),). Each row's prefix is run once and its state shared by
        all its continuations, so that swapping one word for many is not many whole passes; the prefix's own words'
        loss, the same for all of a row's continuations, is left out."""
        gates, emb_gates, words = self._constant_parts(cond)
        h, c = (s[0] for s in self._state(cond))
        w_hh, dev = self.lstm.weight_hh_l0.T, cond.device
        inp = torch.from_numpy(_padded([[bos] + list(p) for p in prefixes])).to(dev)
        last = torch.tensor([len(p) for p in prefixes], device=dev)
        H, C = h.clone(), c.clone()
        for t in range(inp.shape[1]):  # a row's state after its last prefix word is kept
            h, c = _cell(gates + emb_gates[inp[:, t]] + h @ w_hh, c)
            H[last == t], C[last == t] = h[last == t], c[last == t]
        w = torch.as_tensor(np.asarray(which, np.int64), device=dev)
        tok = torch.from_numpy(_padded(conts)).to(dev)
        # the first word of every continuation of a row comes from the same state: its word distribution once per row
        first = -torch.log_softmax(H @ self.out.weight.T + words, 1)[w, tok[:, 0]]
        return first + self._rest((H, C, gates, words, emb_gates, w_hh), w, tok)

    def _rest(self, state, w: torch.Tensor, tok: torch.Tensor) -> torch.Tensor:
        """The loss of each continuation after its first word (continuation_losses): rows w of the prefix states."""
        H, C, gates, words, emb_gates, w_hh = state
        rows = torch.arange(len(tok), device=H.device)
        h, c, gates, words = H[w], C[w], gates[w], words[w]
        total = torch.zeros(len(tok), device=H.device)
        for t in range(1, tok.shape[1]):
            going = tok[rows, t] != 0  # a continuation that has ended leaves the batch
            if not going.all():
                rows, h, c, gates, words = (x[going] for x in (rows, h, c, gates, words))
            h, c = _cell(gates + emb_gates[tok[rows, t - 1]] + h @ w_hh, c)
            total[rows] += F.cross_entropy(h @ self.out.weight.T + words, tok[rows, t], reduction="none")
        return total

    def describe(self, cond: torch.Tensor, vocab, beam: int = 1) -> List[str]:
        """The most likely expression per conditioning row (greedy, batched; or beam search)."""
        ids = self.greedy(cond, vocab.bos, vocab.eos) if beam <= 1 else self.beam(cond, vocab.bos, vocab.eos, beam)
        return [vocab.decode(s) for s in ids]

    def _constant_parts(self, cond: torch.Tensor):
        """What a step's gates and word logits take from `cond`, which is the same at every step, computed once;
        and the embedding table already multiplied into the gates, so a decoding step is a lookup plus h @ W_hh."""
        E = self.embed.embedding_dim
        w_ih = self.lstm.weight_ih_l0
        gates = cond @ w_ih[:, E:].T + self.lstm.bias_ih_l0 + self.lstm.bias_hh_l0
        words = self.out.bias + self.skip(cond) if self.skip is not None else self.out.bias.expand(len(cond), -1)
        return gates, self._embedding_gates(), words

    def _embedding_gates(self) -> torch.Tensor:
        """embed.weight @ W_ih[:, :E].T, (V, 4H): the same for every call while the weights stay as they are, so kept
        with the weights' identity and in-place version counters and made again only when they change."""
        emb, w_ih = self.embed.weight, self.lstm.weight_ih_l0
        key = (emb.data_ptr(), emb._version, w_ih.data_ptr(), w_ih._version)
        kept = self.__dict__.get("_emb_gates")
        if kept is None or kept[0] != key:
            kept = (key, (emb @ w_ih[:, :self.embed.embedding_dim].T).detach())
            self.__dict__["_emb_gates"] = kept  # one assignment: concurrent callers see the old pair or the new one
        return kept[1]

    @torch.no_grad()
    def greedy(self, cond: torch.Tensor, bos: int, eos: int, max_len: int = MAX_LEN) -> List[List[int]]:
        """Most likely word sequence per sample, decoded for the whole batch at once. The same LSTM step as
        nn.LSTM (gates i, f, g, o) written out, so that the conditioning's share is computed once, not per step,
        and a row leaves the batch when it has said <eos>."""
        B = cond.shape[0]
        gates, emb_gates, words = self._constant_parts(cond)
        h, c = (s[0] for s in self._state(cond))
        w_hh, w_out = self.lstm.weight_hh_l0.T, self.out.weight.T
        tok = torch.full((B,), bos, dtype=torch.long, device=cond.device)
        out = torch.zeros((B, max_len + 1), dtype=torch.long, device=cond.device)
        rows = torch.arange(B, device=cond.device)
        for t in range(max_len + 1):
            h, c = _cell(gates + emb_gates[tok] + h @ w_hh, c)
            tok = (h @ w_out + words).argmax(1)
            out[rows, t] = tok
            going = tok != eos
            if not going.all():
                rows, tok, h, c, gates, words = (x[going] for x in (rows, tok, h, c, gates, words))
                if not len(rows):
                    break
        return [[i for i in row if i != 0 and i != eos] for row in out.tolist()]

    @torch.no_grad()
    def beam(self, cond: torch.Tensor, bos: int, eos: int, width: int = 3, max_len: int = MAX_LEN) -> List[List[int]]:
        """Beam search, one sample at a time (used for questions, where a few words matter)."""
        results = []
        for b in range(cond.shape[0]):
            c = cond[b:b + 1]
            beams: List[Tuple[float, List[int], Tuple]] = [(0.0, [bos], self._state(c))]
            finished: List[Tuple[float, List[int]]] = []
            for _ in range(max_len + 1):
                cand = []
                for score, seq, state in beams:
                    x = torch.cat([self.embed(torch.tensor([[seq[-1]]], device=c.device)), c[:, None]], 2)
                    h, st = self.lstm(x, state)
                    lp = F.log_softmax(self._words(h, c[:, None])[:, -1], -1)[0]
                    top = lp.topk(width)
                    for v, i in zip(top.values.tolist(), top.indices.tolist()):
                        cand.append((score + v, seq + [i], st))
                cand.sort(key=lambda s: -s[0])
                beams = []
                for s in cand[:width]:
                    (finished.append((s[0] / len(s[1]), s[1])) if s[1][-1] == eos else beams.append(s))
                if not beams:
                    break
            best = max(finished or [(s / len(q), q) for s, q, _ in beams])[1]
            results.append([i for i in best[1:] if i != eos])
        return results


def _cell(gates: torch.Tensor, c: torch.Tensor) -> Tuple[torch.Tensor, torch.Tensor]:
    """One nn.LSTM cell update from its summed gate inputs (order i, f, g, o): the new (h, c)."""
    i, f, g, o = gates.chunk(4, 1)
    c = torch.sigmoid(f) * c + torch.sigmoid(i) * torch.tanh(g)
    return torch.sigmoid(o) * torch.tanh(c), c


def _padded(seqs: Sequence[Sequence[int]]) -> np.ndarray:
    """(len(seqs), longest) int64 ids, zero-padded."""
    out = np.zeros((len(seqs), max(map(len, seqs))), np.int64)
    for i, s in enumerate(seqs):
        out[i, :len(s)] = s
    return out


def pad_batch(seqs: Sequence[Sequence[int]], bos: int) -> Tuple[torch.Tensor, torch.Tensor]:
    """Encoded expressions (each ending in <eos>) -> (inputs with <bos>, targets), zero-padded."""
    T = max(len(s) for s in seqs)
    inp = torch.zeros((len(seqs), T), dtype=torch.long)
    tgt = torch.zeros((len(seqs), T), dtype=torch.long)
    for i, s in enumerate(seqs):
        inp[i, 0] = bos
        inp[i, 1:len(s)] = torch.tensor(s[:-1])
        tgt[i, :len(s)] = torch.tensor(s)
    return inp, tgt
