"""Alexa custom-skill request and response JSON: the refusal type, the request envelope read with its shape and
nesting checked (parse_json), and the spoken response (speech_response)."""
from __future__ import annotations

import json
import math


class VerificationError(Exception):
    """A request that must be refused; `status` is the HTTP status to answer with."""

    def __init__(self, reason: str, status: int = 400):
        super().__init__(reason)
        self.status = status


MAX_DEPTH = 32  # Alexa envelopes nest about 6 levels; deeper bodies are refused before the JSON is parsed


def json_depth(text: str, limit: int = MAX_DEPTH) -> int:
    """How deep [ / { nest in `text` outside strings, counting stops just past `limit` (no recursion: 30,000 levels
    cost a linear scan, not a RecursionError)."""
    depth = best = 0
    in_str = esc = False
    for ch in text:
        if in_str:
            if esc:
                esc = False
            elif ch == "\\":
                esc = True
            elif ch == '"':
                in_str = False
        elif ch == '"':
            in_str = True
        elif ch in "[{":
            depth += 1
            if depth > best:
                best = depth
                if best > limit:
                    return best
        elif ch in "]}":
            depth -= 1
    return best


def _no_constant(name: str):
    raise VerificationError(f"the body holds {name}, which is not JSON")


def parse_json(body: bytes) -> dict:
    """The request envelope, or VerificationError(400) when the body is not a JSON object with a request of the
    right shape (check_envelope); too deep nesting and NaN / Infinity are refused too."""
    try:
        text = body.decode("utf-8")
    except UnicodeDecodeError:
        raise VerificationError("the body is not UTF-8 JSON") from None
    if json_depth(text) > MAX_DEPTH:
        raise VerificationError(f"the body nests deeper than {MAX_DEPTH} levels")
    try:
        env = json.loads(text, parse_constant=_no_constant)
    except (json.JSONDecodeError, RecursionError, ValueError):
        raise VerificationError("the body is not JSON") from None
    check_envelope(env)
    return env


def check_envelope(env) -> None:
    """The fields the bridge reads have the types Alexa sends: request (object) with type (string), timestamp
    (string or finite number), intent (object: name string, slots object of objects with string values)."""
    if not isinstance(env, dict) or not isinstance(env.get("request"), dict):
        raise VerificationError("the body is not an Alexa request envelope")
    req = env["request"]
    if not isinstance(req.get("type", ""), str):
        raise VerificationError("request.type is not a string")
    ts = req.get("timestamp")
    if ts is not None and (isinstance(ts, bool) or not isinstance(ts, (str, int, float))
                           or (isinstance(ts, float) and not math.isfinite(ts))):
        raise VerificationError("request.timestamp is not a string or a finite number")
    if "intent" not in req or req["intent"] is None:
        return
    intent = req["intent"]
    if not isinstance(intent, dict):
        raise VerificationError("request.intent is not an object")
    if not isinstance(intent.get("name", ""), str):
        raise VerificationError("request.intent.name is not a string")
    slots = intent.get("slots")
    if slots is None:
        return
    if not isinstance(slots, dict):
        raise VerificationError("request.intent.slots is not an object")
    for k, v in slots.items():
        if not isinstance(v, dict) or not isinstance(v.get("value") or "", str):
            raise VerificationError(f"slot {k!r} is not an object with a string value")


def speech_response(text: str, end_session: bool, reprompt: str = "") -> dict:
    """A custom-skill response: PlainText outputSpeech, shouldEndSession, and a reprompt while the session stays
    open."""
    resp: dict = {"outputSpeech": {"type": "PlainText", "text": text}, "shouldEndSession": bool(end_session)}
    if reprompt and not end_session:
        resp["reprompt"] = {"outputSpeech": {"type": "PlainText", "text": reprompt}}
    return {"version": "1.0", "response": resp}
