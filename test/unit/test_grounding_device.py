"""device: auto | cpu | cuda for the grounder. auto is CUDA only when torch sees a GPU; cuda without one is refused,
never run on the CPU quietly; on a GPU the answers equal the CPU's (skipped where there is none)."""
import numpy as np
import pytest
import torch

from ingress_ros1 import config
from ingress_ros1.errors import InputError
from ingress_ros1.grounding.pipeline import Grounder
from ingress_ros1.grounding.types import GroundingRequest
from ingress_ros1.models import device


def test_auto_is_cuda_only_when_torch_sees_it():
    assert device.resolve("auto").type == ("cuda" if torch.cuda.is_available() else "cpu")
    assert device.resolve("cpu").type == "cpu"


@pytest.mark.parametrize("name", ["gpu", "", "CUDA", None])
def test_unknown_device_names_are_refused(name):
    with pytest.raises(InputError):
        device.resolve(name)


@pytest.mark.skipif(torch.cuda.is_available(), reason="this machine has a GPU")
def test_cuda_without_a_gpu_is_refused_at_start():
    cfg = config.load("grounding", overrides={"device": "cuda"})
    with pytest.raises(InputError, match="no CUDA device"):
        Grounder(cfg)


def _scene():
    rgb = np.full((120, 200, 3), 190, np.uint8)
    rgb[30:70, 20:60] = (210, 30, 30)
    rgb[30:70, 80:120] = (30, 40, 200)
    rgb[30:70, 140:180] = (200, 40, 40)
    return rgb, np.array([[20, 30, 60, 70], [80, 30, 120, 70], [140, 30, 180, 70]], np.float32)


def test_cpu_grounder_runs_on_the_cpu():
    g = Grounder(config.load("grounding", overrides={"device": "cpu"}))
    assert device.of(g.slstm).type == "cpu" and device.of(g.rlstm).type == "cpu"
    rgb, boxes = _scene()
    res = g.ground(GroundingRequest(rgb, "the red cup on the right", boxes=boxes))
    assert 0 <= res.referred_idx < 3 and len(res.cel) == 3 and all(np.isfinite(res.cel))


@pytest.mark.skipif(not torch.cuda.is_available(), reason="no GPU here")
def test_cuda_answers_equal_the_cpu_answers():
    rgb, boxes = _scene()
    out = {}
    for name in ("cpu", "cuda"):
        g = Grounder(config.load("grounding", overrides={"device": name}))
        out[name] = [g.ground(GroundingRequest(rgb, e, boxes=boxes)) for e in ("the red cup on the right",
                                                                               "the blue cup")]
    for a, b in zip(out["cpu"], out["cuda"]):
        assert (a.referred_idx, a.is_ambiguous, a.captions) == (b.referred_idx, b.is_ambiguous, b.captions)
        np.testing.assert_allclose(a.cel, b.cel, atol=1e-3)
