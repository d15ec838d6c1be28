"""Settings of config/record.yaml: one frozen dataclass per section, checked when the file loads."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple


@dataclass(frozen=True)
class RecordSettings:
    """config/record.yaml: what `./ingress record` puts in a bag."""
    topics: Tuple[str, ...]  # topics recorded (absolute names)


SCHEMA = RecordSettings
