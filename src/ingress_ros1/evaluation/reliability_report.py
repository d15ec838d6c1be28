"""Runs a fuzz schedule through a backend and turns the outcomes into figures and the generated "Reliability"
section of docs/BENCHMARKS.md (its own markers; every other section is kept as it is)."""
from __future__ import annotations

import time
from collections import Counter
from pathlib import Path
from typing import Callable, Dict, List, Optional

import numpy as np

from .reliability import BOXES, Case, Outcome, judge
from .report import machine, replace_section

BEGIN, END = "<!-- reliability:begin -->", "<!-- reliability:end -->"


def run(cases: List[Case], templates: List[Case], call: Callable[[Case], Outcome],
        rss: Callable[[], Optional[float]] = lambda: None, warmup: int = 0, rss_every: int = 250,
        progress: Callable[[str], None] = lambda s: None) -> Dict:
    """Each template alone first (the answers good requests must repeat), `warmup` cases unscored, then `cases`;
    RSS is read after warm-up and every `rss_every` cases. Returns the figures."""
    alone = {t.template: call(t) for t in templates}
    for c in cases[:warmup]:
        call(c)
    rss0, series = rss(), []
    wrong: Counter = Counter()
    examples: Dict[str, str] = {}
    kinds: Counter = Counter()
    good_ms, all_ms, crashes, internal, same, correct, goods = [], [], 0, 0, 0, 0, 0
    t0 = time.monotonic()
    for i, c in enumerate(cases[warmup:]):
        if i % rss_every == 0:
            series.append(rss())
            progress(f"{i} requests, {crashes} crashes, {internal} internal errors, {sum(wrong.values())} wrong, "
                     f"RSS {series[-1]} MB")
        out = call(c)
        kinds[c.kind] += 1
        all_ms.append(out.ms)
        crashes += out.crashed
        internal += out.internal
        why = judge(c, out, alone)
        if why:
            wrong[c.kind] += 1
            examples.setdefault(c.kind, why[:160])
        if c.kind == "good":
            goods += 1
            good_ms.append(out.ms)
            same += out.answer() == alone[c.template].answer()
            correct += out.success and not out.ambiguous and out.referred == c.target
    series.append(rss())
    rss1 = series[-1]
    return {"requests": len(cases) - warmup, "warmup": warmup, "seconds": round(time.monotonic() - t0, 1),
            "crashes": crashes, "internal_errors": internal, "wrong": sum(wrong.values()),
            "wrong_by_kind": dict(wrong), "wrong_examples": examples, "kinds": len(kinds),
            "good": goods, "good_same_as_alone": same, "good_correct": correct,
            "templates_correct": sum(alone[t.template].success and alone[t.template].referred == t.target
                                     and not alone[t.template].ambiguous for t in templates),
            "templates": len(templates), "boxes": BOXES,
            "good_ms": _pct(good_ms), "all_ms": _pct(all_ms), "over_2s": int(np.sum(np.asarray(all_ms) > 2000)),
            "rss_start_mb": _r(rss0), "rss_end_mb": _r(rss1),
            "rss_growth_mb": _r(rss1 - rss0) if rss0 is not None and rss1 is not None else None,
            "rss_series_mb": [_r(v) for v in series]}


def _r(v):
    return None if v is None else round(float(v), 1)


def _pct(ms: List[float]) -> Dict[str, float]:
    if not ms:
        return {"p50": 0.0, "p95": 0.0, "max": 0.0}
    a = np.asarray(ms)
    return {"p50": round(float(np.percentile(a, 50)), 1), "p95": round(float(np.percentile(a, 95)), 1),
            "max": round(float(a.max()), 1)}


def summary(f: Dict) -> str:
    """The figures as the lines `ingress soak` prints."""
    g = f["good"] or 1
    return "\n".join([
        f"requests {f['requests']} after {f['warmup']} warm-up, {f['kinds']} kinds, {f['seconds']} s",
        f"crashes (no answer) {f['crashes']}; internal errors {f['internal_errors']}; wrong outcomes {f['wrong']}"
        + (f" {f['wrong_by_kind']}" if f["wrong"] else ""),
        f"RSS {f['rss_start_mb']} -> {f['rss_end_mb']} MB after warm-up (growth {f['rss_growth_mb']} MB)",
        f"good requests {f['good']}: answered as when alone {100 * f['good_same_as_alone'] / g:.1f} %, "
        f"naming the right object {100 * f['good_correct'] / g:.1f} %; latency p50 {f['good_ms']['p50']} ms, "
        f"p95 {f['good_ms']['p95']}, max {f['good_ms']['max']} ({f['boxes']} boxes)",
        f"all requests: p50 {f['all_ms']['p50']} ms, max {f['all_ms']['max']} ms, over 2 s: {f['over_2s']}",
    ])


def section(f: Dict, command: str) -> str:
    g = f["good"] or 1
    ok = lambda b: "met" if b else "missed"
    growth = f["rss_growth_mb"]
    rows = [
        ("crashes (no answer)", f["crashes"], "0", ok(f["crashes"] == 0)),
        ("internal errors", f["internal_errors"], "0", ok(f["internal_errors"] == 0)),
        ("wrong outcomes (refused / answered / changed answer)", f["wrong"], "0", ok(f["wrong"] == 0)),
        ("RSS growth after warm-up (MB)", growth, "< 50", ok(growth is not None and growth < 50)),
        ("good requests answered as when alone", f"{100 * f['good_same_as_alone'] / g:.1f} %", "100 %",
         ok(f["good_same_as_alone"] == f["good"])),
        (f"requests over 2 s (good ones have {f['boxes']} boxes)", f["over_2s"], "0", ok(f["over_2s"] == 0)),
    ]
    L = [BEGIN, "## Reliability", "", f"Machine: {machine()}. Command: `{command}`.", "",
         f"{f['requests']} fuzzed `/ingress/ground` requests against the real grounding_server (image, depth and "
         f"intrinsics in the request), after {f['warmup']} warm-up requests: {f['good']} good ones on two rendered "
         f"{f['boxes']}-box scenes ({f['templates']} templates, each also run alone first), the rest {f['kinds'] - 1} "
         "kinds of hostile or careless ones (NaN / infinite / zero intrinsics, implausible depth, repeated or "
         "out-of-range indices, bad or too many boxes, odd text, broken messages). Generated by `make soak`.", "",
         "| figure | measured | target | |", "|---|---|---|---|"]
    L += [f"| {a} | {b} | {c} | {d} |" for a, b, c, d in rows]
    L += ["",
          f"Good requests: p50 {f['good_ms']['p50']} ms, p95 {f['good_ms']['p95']} ms, max {f['good_ms']['max']} ms; "
          f"naming the right object {100 * f['good_correct'] / g:.1f} % ({f['templates_correct']} of {f['templates']} "
          f"templates alone). All requests: p50 {f['all_ms']['p50']} ms, max {f['all_ms']['max']} ms. "
          f"RSS {f['rss_start_mb']} -> {f['rss_end_mb']} MB; every 250 requests: "
          + ", ".join(str(v) for v in f["rss_series_mb"]) + "."]
    if f["wrong_examples"]:
        L += ["",
              "Wrong outcomes, first of each kind: " + "; ".join(f"{k}: {v}" for k, v in f["wrong_examples"].items())]
    L += ["", END]
    return "\n".join(L)


def write(path: Path, text: str) -> None:
    replace_section(path, BEGIN, END, text)
