"""The annotated grounding picture (as in the paper's figures): red box = referred object, blue dashed = other
candidates, thin grey = the rest, with the expression and the answer or question written above."""
from __future__ import annotations

import cv2
import numpy as np

from .types import GroundingResult

RED, BLUE, GREY, WHITE, BLACK = (220, 30, 30), (40, 90, 230), (170, 170, 170), (255, 255, 255), (0, 0, 0)


def _dashed_rect(img, p1, p2, colour, thickness=2, dash=10):
    (x1, y1), (x2, y2) = p1, p2
    for a, b in (((x1, y1), (x2, y1)), ((x2, y1), (x2, y2)), ((x2, y2), (x1, y2)), ((x1, y2), (x1, y1))):
        length = int(np.hypot(b[0] - a[0], b[1] - a[1]))
        for s in range(0, length, 2 * dash):
            t0, t1 = s / max(length, 1), min(s + dash, length) / max(length, 1)
            q0 = (int(a[0] + (b[0] - a[0]) * t0), int(a[1] + (b[1] - a[1]) * t0))
            q1 = (int(a[0] + (b[0] - a[0]) * t1), int(a[1] + (b[1] - a[1]) * t1))
            cv2.line(img, q0, q1, colour, thickness, cv2.LINE_AA)


def _label(img, text, org, colour):
    (w, h), _ = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, 0.5, 1)
    x, y = max(org[0], 0), max(org[1], h + 4)
    cv2.rectangle(img, (x, y - h - 4), (x + w + 4, y + 2), colour, -1)
    cv2.putText(img, text, (x + 2, y - 2), cv2.FONT_HERSHEY_SIMPLEX, 0.5, WHITE, 1, cv2.LINE_AA)


def annotate(rgb: np.ndarray, res: GroundingResult, expression: str) -> np.ndarray:
    img = rgb.copy()
    cands = set(res.candidate_idxs) if res.is_ambiguous else set()
    for i, b in enumerate(res.boxes):
        p1, p2 = (int(b[0]), int(b[1])), (int(b[2]), int(b[3]))
        if i == res.referred_idx:
            continue
        if i in cands:
            _dashed_rect(img, p1, p2, BLUE, 2)
            _label(img, f"{i}", (p1[0], p1[1] - 2), BLUE)
        else:
            cv2.rectangle(img, p1, p2, GREY, 1, cv2.LINE_AA)
    if res.referred_idx >= 0:
        b = res.boxes[res.referred_idx]
        p1, p2 = (int(b[0]), int(b[1])), (int(b[2]), int(b[3]))
        cv2.rectangle(img, p1, p2, RED, 3, cv2.LINE_AA)
        _label(img, f"{res.referred_idx}: {res.captions[res.referred_idx]}", (p1[0], p1[1] - 4), RED)
    if res.referred_idx < 0:
        answer = res.message
    elif res.is_ambiguous:
        answer = f"ambiguous ({len(res.candidate_idxs)} candidates): {res.question}"
    else:
        answer = f"-> box {res.referred_idx}"
    bar = np.full((56, img.shape[1], 3), 30, np.uint8)
    cv2.putText(bar, f'"{expression}"', (8, 22), cv2.FONT_HERSHEY_SIMPLEX, 0.65, WHITE, 1, cv2.LINE_AA)
    cv2.putText(bar, answer, (8, 46), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (255, 200, 120), 1, cv2.LINE_AA)
    return np.vstack([bar, img])
