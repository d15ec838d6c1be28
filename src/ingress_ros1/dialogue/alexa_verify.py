"""Alexa request verification (certificate URL, chain, SAN, expiry, signature over the raw body, timestamp,
application id). Amazon's ask-sdk-webservice-support is not used: its chain check needs oscrypto 1.3.0, which
cannot load this machine's OpenSSL 3.0.x, so this is written on `cryptography`."""
from __future__ import annotations

import base64
import datetime as dt
import math
import posixpath
import threading
import time
import urllib.request
from collections import OrderedDict
from dataclasses import dataclass
from typing import Callable, List, Mapping, Optional
from urllib.parse import urlparse

from cryptography import x509
from cryptography.exceptions import InvalidSignature
from cryptography.hazmat.primitives import hashes
from cryptography.hazmat.primitives.asymmetric import ec, padding, rsa
from cryptography.x509.oid import ExtensionOID

from .alexa import VerificationError, parse_json

CERT_HOST = "s3.amazonaws.com"
CERT_PATH = "/echo.api/"
CERT_DOMAIN = "echo-api.amazon.com"


@dataclass
class VerifierSettings:
    """config/dialogue.yaml's `bridge.verify` section (meanings and units there; no values here)."""
    application_ids: List[str]
    timestamp_tolerance_s: float
    trusted_ca_file: str
    fetch_timeout_s: float
    cert_cache_s: float
    cert_cache_entries: int

    @classmethod
    def from_config(cls, d: dict) -> "VerifierSettings":
        """From a `bridge.verify` section already checked by config.load."""
        return cls(**{k: d[k] for k in cls.__dataclass_fields__})

    @classmethod
    def shipped(cls, **overrides) -> "VerifierSettings":
        """The shipped config/dialogue.yaml values, with `overrides` (tests)."""
        from .. import config
        return cls.from_config({**config.load("dialogue")["bridge"]["verify"], **overrides})


def check_cert_url(url: str) -> None:
    """SignatureCertChainUrl rules: https, host s3.amazonaws.com, normalised path under /echo.api/, port 443."""
    try:
        u = urlparse(url or "")
        port = u.port
    except ValueError:
        raise VerificationError("SignatureCertChainUrl is not a URL") from None
    if u.scheme.lower() != "https":
        raise VerificationError(f"certificate URL scheme {u.scheme!r} is not https")
    if (u.hostname or "").lower() != CERT_HOST:
        raise VerificationError(f"certificate URL host {u.hostname!r} is not {CERT_HOST}")
    if not posixpath.normpath(u.path or "/").startswith(CERT_PATH):
        raise VerificationError(f"certificate URL path {u.path!r} is not under {CERT_PATH}")
    if port is not None and port != 443:
        raise VerificationError(f"certificate URL port {port} is not 443")


def normalise_cert_url(url: str) -> str:
    """The certificate URL as one key: lower-case scheme and host, the default port dropped, the path normalised
    (so https://S3.amazonaws.com:443/echo.api/../echo.api/x.pem and https://s3.amazonaws.com/echo.api/x.pem match)."""
    u = urlparse(url)
    return f"https://{(u.hostname or '').lower()}{posixpath.normpath(u.path or '/')}"


def split_pem(data: bytes) -> List[x509.Certificate]:
    """Every certificate of a PEM bundle, in order."""
    out, end = [], b"-----END CERTIFICATE-----"
    for part in data.split(end)[:-1]:
        start = part.find(b"-----BEGIN CERTIFICATE-----")
        if start >= 0:
            out.append(x509.load_pem_x509_certificate(part[start:] + end + b"\n"))
    return out


def _signed_by(cert: x509.Certificate, issuer: x509.Certificate) -> bool:
    key = issuer.public_key()
    try:
        if isinstance(key, rsa.RSAPublicKey):
            key.verify(cert.signature, cert.tbs_certificate_bytes, padding.PKCS1v15(), cert.signature_hash_algorithm)
        elif isinstance(key, ec.EllipticCurvePublicKey):
            key.verify(cert.signature, cert.tbs_certificate_bytes, ec.ECDSA(cert.signature_hash_algorithm))
        else:
            return False
    except (InvalidSignature, ValueError, TypeError):
        return False
    return cert.issuer == issuer.subject


def _is_ca(cert: x509.Certificate) -> bool:
    try:
        return bool(cert.extensions.get_extension_for_oid(ExtensionOID.BASIC_CONSTRAINTS).value.ca)
    except x509.ExtensionNotFound:
        return False


def check_chain(certs: List[x509.Certificate], roots: List[x509.Certificate], now: dt.datetime) -> x509.Certificate:
    """The signing (first) certificate, after checking dates, its SAN, each link and a trusted root at the end."""
    if not certs:
        raise VerificationError("the certificate chain is empty")
    for c in certs:
        if not c.not_valid_before <= now <= c.not_valid_after:
            raise VerificationError(f"certificate {c.subject.rfc4514_string()} is expired or not yet valid")
    leaf = certs[0]
    try:
        names = leaf.extensions.get_extension_for_oid(ExtensionOID.SUBJECT_ALTERNATIVE_NAME).value
        dns = names.get_values_for_type(x509.DNSName)
    except x509.ExtensionNotFound:
        dns = []
    if CERT_DOMAIN not in dns:
        raise VerificationError(f"the signing certificate's SAN does not contain {CERT_DOMAIN}")
    for child, parent in zip(certs, certs[1:]):
        if not (_is_ca(parent) and _signed_by(child, parent)):
            raise VerificationError("the certificate chain is broken")
    top = certs[-1]
    fp = top.fingerprint(hashes.SHA256())
    if not any(r.fingerprint(hashes.SHA256()) == fp or (_is_ca(r) and _signed_by(top, r)) for r in roots):
        raise VerificationError("the certificate chain does not end at a trusted root")
    return leaf


def check_signature(leaf: x509.Certificate, headers: Mapping[str, str], body: bytes) -> None:
    """Signature-256 (SHA-256) and/or Signature (SHA-1), base64 RSA PKCS#1 v1.5 over the raw body; one is needed."""
    key = leaf.public_key()
    if not isinstance(key, rsa.RSAPublicKey):
        raise VerificationError("the signing certificate has no RSA key")
    found = False
    for name, algo in (("signature-256", hashes.SHA256()), ("signature", hashes.SHA1())):
        value = headers.get(name)
        if not value:
            continue
        found = True
        try:
            key.verify(base64.b64decode(value, validate=False), body, padding.PKCS1v15(), algo)
        except (InvalidSignature, ValueError):
            raise VerificationError(f"the {name} header does not match the body") from None
    if not found:
        raise VerificationError("the request carries no Signature-256 or Signature header")


def parse_timestamp(value) -> float:
    """Alexa's request.timestamp (ISO 8601, e.g. 2024-01-01T12:00:00Z; or epoch milliseconds) as epoch seconds."""
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise VerificationError(f"request timestamp must be a string or a number, got {type(value).__name__}")
    if isinstance(value, (int, float)):
        try:
            v = float(value) / 1000.0
        except OverflowError:
            v = math.inf
        if not math.isfinite(v):
            raise VerificationError("request timestamp is not a finite number")
        return v
    try:
        t = dt.datetime.fromisoformat(value.replace("Z", "+00:00"))
    except ValueError:
        raise VerificationError(f"request timestamp {value!r} is not ISO 8601") from None
    if t.tzinfo is None:
        t = t.replace(tzinfo=dt.timezone.utc)
    return t.timestamp()


def application_id(envelope: dict) -> str:
    """The skill's application id from context.System.application or session.application."""
    for path in (("context", "System", "application", "applicationId"), ("session", "application", "applicationId")):
        d = envelope
        for k in path:
            d = d.get(k) if isinstance(d, dict) else None
        if isinstance(d, str):
            return d
    return ""


class RequestVerifier:
    """Checks one Alexa request (headers + raw body) and returns its parsed JSON, or raises VerificationError.

    `fetch(url) -> bytes` gets the certificate chain (default: HTTPS GET); tests point it at a local server."""

    def __init__(self, settings: VerifierSettings, fetch: Optional[Callable[[str], bytes]] = None,
                 roots: Optional[List[x509.Certificate]] = None, clock: Callable[[], float] = time.time):
        self.cfg, self.clock = settings, clock
        self.fetch = fetch or self._https_get
        self.roots = roots if roots is not None else split_pem(open(settings.trusted_ca_file, "rb").read())
        self._cache: "OrderedDict[str, tuple]" = OrderedDict()  # normalised URL -> (fetched at, chain), LRU
        self._lock = threading.Lock()
        self._use_lock = threading.Lock()

    def _https_get(self, url: str) -> bytes:
        with urllib.request.urlopen(url, timeout=self.cfg.fetch_timeout_s) as r:
            return r.read(256 * 1024)

    def _chain(self, url: str) -> List[x509.Certificate]:
        """The chain at `url`, from a bounded LRU cache keyed by the normalised URL (cert_cache_entries)."""
        key = normalise_cert_url(url)
        with self._lock:
            hit = self._cache.get(key)
            if hit and self.clock() - hit[0] < self.cfg.cert_cache_s:
                self._cache.move_to_end(key)
                return hit[1]
        try:
            certs = split_pem(self.fetch(key))
        except (OSError, ValueError) as e:
            raise VerificationError(f"cannot get the certificate chain: {e}") from None
        with self._lock:
            self._cache[key] = (self.clock(), certs)
            self._cache.move_to_end(key)
            while len(self._cache) > max(1, int(self.cfg.cert_cache_entries)):
                self._cache.popitem(last=False)
        return certs

    @property
    def cached_chains(self) -> int:
        return len(self._cache)

    def verify(self, headers: Mapping[str, str], body: bytes) -> dict:
        h = {k.lower(): v for k, v in headers.items()}
        url = h.get("signaturecertchainurl", "")
        check_cert_url(url)
        now = dt.datetime.utcfromtimestamp(self.clock())
        chain = self._chain(url)
        with self._use_lock:  # cached certificate objects may not be read from two threads at once ("Already borrowed")
            leaf = check_chain(chain, self.roots, now)
            check_signature(leaf, h, body)
        envelope = parse_json(body)
        ts = parse_timestamp((envelope.get("request") or {}).get("timestamp", ""))
        if abs(self.clock() - ts) > self.cfg.timestamp_tolerance_s:
            raise VerificationError(f"the request timestamp is {self.clock() - ts:.0f} s off")
        app = application_id(envelope)
        if app not in self.cfg.application_ids:
            raise VerificationError(f"application id {app!r} is not this skill's")
        return envelope
