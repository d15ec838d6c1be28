"""The grounding networks: vocabulary, a tiny real training run whose loss falls, checkpoint round trips, metrics."""
import numpy as np
import pytest
import torch

from ingress_ros1 import config
from ingress_ros1.corpus.dataset import Job, build
from ingress_ros1.models import checkpoint
from ingress_ros1.models.features import encode
from ingress_ros1.models.caption_lstm import CaptionLSTM
from ingress_ros1.models.rlstm import RLSTM
from ingress_ros1.models.vocab import MAX_LEN, Vocab, tokenize
from ingress_ros1.training import metrics
from ingress_ros1.training.regions import load, oracle_set
from ingress_ros1.training.train_rlstm import train as train_rlstm
from ingress_ros1.training.train_slstm import train as train_slstm


def test_vocab_unknown_words_and_length():
    v = Vocab.build(["the red cup", "the blue bowl"])
    ids = v.encode("the GREEN cup, please!")
    assert v.itos[ids[1]] == "<unk>" and v.itos[ids[-1]] == "<eos>"
    assert v.decode(ids) == "the <unk> cup <unk>"
    assert len(v.encode(" ".join(["cup"] * 40))) == MAX_LEN + 1
    assert tokenize("the person's Cup") == ["the", "person's", "cup"]
    assert v.known_fraction("xyzzy plugh") == 0 and v.known_fraction("the cup") == 1


@pytest.fixture(scope="module")
def tiny_dataset(tmp_path_factory):
    out = tmp_path_factory.mktemp("tiny_corpus")
    corpus_cfg = config.load("corpus")
    corpus_cfg["split_cycle"] = {"train": 3, "val": 1, "testA": 1, "testB": 1}
    build(Job(str(out), 3, config.load("world"), corpus_cfg), 12, workers=1, progress=False)
    return out


@pytest.fixture(scope="module")
def tiny_models(tiny_dataset, tmp_path_factory):
    d = tmp_path_factory.mktemp("tiny_models")
    cfg = config.load("training")
    s_cfg = dict(cfg["slstm"], batch=16)
    r_cfg = dict(cfg["rlstm"], items_per_epoch=64, batch=8, landmark_prior=1.0)  # the prior's training path too
    s_extra = train_slstm(str(tiny_dataset), d / "s.pt", s_cfg, seed=1, progress=False, epochs=4)
    r_extra = train_rlstm(str(tiny_dataset), d / "r.pt", d / "s.pt", r_cfg, seed=1, progress=False, epochs=4)
    return d, s_extra, r_extra


def test_training_loss_falls(tiny_models):
    d, s_extra, r_extra = tiny_models
    h = [e["train_loss"] for e in s_extra["history"]]
    assert h[-1] < h[0] * 0.9, h
    h = [e["train_loss"] for e in r_extra["history"]]
    assert all(b < a for a, b in zip(h, h[1:])), h
    assert (d / "s.png").stat().st_size > 1000 and (d / "r.png").stat().st_size > 1000  # loss curves


def test_checkpoint_round_trip_gives_identical_outputs(tiny_models, tiny_dataset, tmp_path):
    d, _, _ = tiny_models
    s, extra = checkpoint.load(d / "s.pt", "slstm")
    checkpoint.save(tmp_path / "again.pt", s, "slstm", extra)
    s2, _ = checkpoint.load(tmp_path / "again.pt", "slstm")
    rs = load(str(tiny_dataset), ["train"], progress=False)
    f1, f2 = encode(s.encoder, rs.crops[:5], rs.geom[:5]), encode(s2.encoder, rs.crops[:5], rs.geom[:5])
    assert torch.equal(f1, f2)
    assert torch.equal(s.cel(f1, "the red cup"), s2.cel(f2, "the red cup"))
    assert s.captions(f1) == s2.captions(f2)
    with pytest.raises(Exception, match="rlstm"):
        checkpoint.load(d / "s.pt", "rlstm")


def test_resume_refuses_a_different_run(tiny_models, tiny_dataset):
    d, _, _ = tiny_models
    cfg = dict(config.load("training")["slstm"], batch=16, hidden=64)  # other settings than the saved state
    with pytest.raises(Exception, match="different training run"):
        train_slstm(str(tiny_dataset), d / "s.pt", cfg, seed=1, progress=False, epochs=5)


def test_metrics_run_on_held_out_split(tiny_models, tiny_dataset):
    d, _, _ = tiny_models
    s, _ = checkpoint.load(d / "s.pt", "slstm")
    r, _ = checkpoint.load(d / "r.pt", "rlstm")
    rs = load(str(tiny_dataset), ["testA", "testB"], progress=False)
    m = metrics.slstm_metrics(s, rs)
    assert m["regions"] > 0 and 0 <= m["caption_category_acc"] <= 1
    mr = metrics.rlstm_metrics(s, r, rs)
    assert mr["relational_expressions"] > 0 and 0 <= mr["pair_top1_oracle_set"] <= 1


def test_oracle_set_is_the_description_pool_and_pairs_stay_inside_it(tiny_models, tiny_dataset):
    d, _, _ = tiny_models
    s, _ = checkpoint.load(d / "s.pt", "slstm")
    r, _ = checkpoint.load(d / "r.pt", "rlstm")
    rs = load(str(tiny_dataset), ["train", "val", "testA", "testB"], progress=False)
    n = 0
    for im, rec, refs, ctxs, fr, fc, g in metrics.relational_pairs(s, rs, 50):
        pool = oracle_set(im, rec)
        assert pool == im.notes[rec.id]["pool"] and rec.target in pool
        n += 1
        # the lowest-loss referent is one of R' whatever R' is, here a single other region
        other = next(i for i in range(len(im.boxes)) if i != rec.target)
        assert metrics.lowest_loss_referent(s, r, im, rec, refs, ctxs, fr, fc, g, [other]) == other
    assert n > 0
    im = rs.images[0]
    rec = im.records[0]
    im.notes = {}  # a manifest without the corpus's notes: the target's category (truth), else every region
    assert oracle_set(im, rec) == [i for i,
                                   o in enumerate(im.truth) if o["category"] == im.truth[rec.target]["category"]]
    im.truth = None
    assert oracle_set(im, rec) == list(range(len(im.boxes)))


def test_caption_parsing():
    assert metrics.caption_category("the orange ball") == "ball"
    assert metrics.caption_category("the big orange orange") == "orange"
    assert metrics.caption_category("a rubber duck") == "toy duck"
    assert metrics.caption_names_colour("the orange orange", "orange", "orange")
    assert not metrics.caption_names_colour("the orange", "orange", "orange")
    assert metrics.caption_names_colour("the gray mug", "grey", "mug")


def test_lr_drop_for_the_last_epochs_and_resumed_training_time():
    from ingress_ros1.training import loop
    opt = torch.optim.Adam([torch.nn.Parameter(torch.zeros(1))], lr=1.0)
    lrs = [loop.set_lr(opt, 0.002, ep, 16, 0.1, 2) for ep in range(16)]
    assert lrs[:14] == [0.002] * 14 and lrs[14:] == pytest.approx([0.0002, 0.0002])
    assert opt.param_groups[0]["lr"] == pytest.approx(0.0002)
    assert loop.set_lr(opt, 0.002, 15, 16) == 0.002  # no drop configured
    # a resumed run counts the epochs of the earlier process (their seconds are in the history)
    assert loop.train_seconds([{"seconds": 50.0}, {"seconds": 60.0}], 60.0) == 110.0
    assert loop.train_seconds([{"epoch": 0}], 42.0) == 42.0


def test_relation_balanced_sampling_weights():
    from types import SimpleNamespace
    from ingress_ros1.training.train_rlstm import sampling_weights
    recs = [SimpleNamespace(id=str(i)) for i in range(4)]
    notes = {"0": {"relation": "left_of"}, "1": {"relation": "left_of"}, "2": {"relation": "left_of"},
             "3": {"relation": "middle"}}
    rs = SimpleNamespace(images=[SimpleNamespace(notes=notes)])
    items = [(0, r) for r in recs]
    assert np.allclose(sampling_weights(rs, items, 0.0), 0.25)  # as in the data
    w = sampling_weights(rs, items, 1.0)  # each relation gets half the mass
    assert np.isclose(w[:3].sum(), 0.5) and np.isclose(w[3], 0.5)
    rs.images[0].notes = {}  # no notes (RefCOCO): uniform
    assert np.allclose(sampling_weights(rs, items, 1.0), 0.25)


def test_landmark_phrases_start_after_a_relation_marker():
    from ingress_ros1.models.landmark_prior import landmark_phrases
    marks = ["left of", "to", "between", "and"]
    assert landmark_phrases("the cup to the left of the red bowl", marks) == ["the left of the red bowl",
                                                                              "the red bowl"]
    assert landmark_phrases("the mug between the bowl and the plate", marks) == ["the bowl and the plate", "the plate"]
    assert landmark_phrases("the mug of the acme brand", marks) == []  # a bare "of" is no marker here
    assert landmark_phrases("the red cup", marks) == landmark_phrases("the leftmost cup", marks) == []
    assert landmark_phrases("the marker nearest to where the little duck is", marks) == ["the little duck"]
    assert landmark_phrases("the coffee mug on the red mug's right", marks) == ["the red mug"]
    assert landmark_phrases("the cup on the right", marks) == []  # a side of the table, not a landmark


def test_landmark_prior_scores_the_landmark_phrase_on_each_context(tiny_models, tiny_dataset):
    from ingress_ros1.models.landmark_prior import landmark_prior, pair_cel
    from ingress_ros1.models.pair_features import SPATIAL_DIM
    d, _, _ = tiny_models
    s, _ = checkpoint.load(d / "s.pt", "slstm")
    r, extra = checkpoint.load(d / "r.pt", "rlstm")
    assert r.landmark_prior == extra["arch"]["landmark_prior"] == 1.0  # the prior's settings travel with the checkpoint
    assert r.landmark_markers == tuple(extra["arch"]["landmark_markers"]) and "left of" in r.landmark_markers
    rs = load(str(tiny_dataset), ["train"], progress=False)
    f = encode(s.encoder, rs.crops[:4], rs.geom[:4])
    expr, marks = "the cup to the left of the red bowl", ("to", "left of")
    pri = landmark_prior(s, f, expr, marks, 0.0)
    want = torch.stack([s.cel(f, x) for x in ("the left of the red bowl", "the red bowl")]).min(0).values
    assert torch.allclose(pri, want, atol=1e-5)
    assert torch.equal(landmark_prior(s, f, expr, marks, float(want.min()) * 0.99), torch.zeros(4))  # no region fits
    assert torch.allclose(landmark_prior(s, f, expr, marks, float(want.min()) * 1.01), want, atol=1e-5)
    assert torch.equal(landmark_prior(s, f, "the red cup", marks, 0.0), torch.zeros(4))  # no landmark: no prior
    image = torch.tensor([False, False, False, True])  # ... or, with a penalty, the whole image as the context
    assert torch.equal(landmark_prior(s, f, "the leftmost cup", marks, 0.0, image, 5.0), torch.tensor([5.0, 5, 5, 0]))
    assert torch.equal(landmark_prior(s, f, expr, marks, float(want.min()) * 0.99, image, 5.0),
                       torch.tensor([5.0, 5, 5, 0]))
    ctxs = [0, 1, 1, 2, 3, 0]
    fc = f[ctxs]
    cond = r.condition(f[[1, 0, 2, 1, 0, 3]], fc, torch.zeros((6, SPATIAL_DIM)))
    r.landmark_prior = 0.0
    assert torch.equal(pair_cel(r, s, cond, fc, ctxs, expr), r.cel(cond, expr))
    r.landmark_prior, r.landmark_markers, r.landmark_max_loss = 2.0, marks, 0.0
    assert torch.allclose(pair_cel(r, s, cond, fc, ctxs, expr), r.cel(cond, expr) + 2.0 * pri[ctxs], atol=1e-5)


def test_rlstm_cond_skip_adds_the_conditioning_to_the_word_logits_and_survives_a_round_trip(tiny_models, tmp_path):
    d, _, r_extra = tiny_models
    r, extra = checkpoint.load(d / "r.pt", "rlstm")
    assert r_extra["arch"]["cond_skip"] is True and r.lm.skip is not None  # config/training.yaml turns it on
    cond = torch.randn(4, r.lm.init_h.in_features)
    before = r.cel(cond, "the cup left of the bowl")
    checkpoint.save(tmp_path / "again.pt", r, "rlstm", extra)
    r2, _ = checkpoint.load(tmp_path / "again.pt", "rlstm")
    assert torch.equal(before, r2.cel(cond, "the cup left of the bowl"))
    assert r2.captions(cond) == r.captions(cond)
    with torch.no_grad():
        r2.lm.skip.weight.zero_()
        r2.lm.skip.bias.zero_()
    assert not torch.allclose(before, r2.cel(cond, "the cup left of the bowl"))  # the skip path is really used
    old = dict(extra, arch={k: v for k, v in extra["arch"].items() if k != "cond_skip"})  # a checkpoint from before it
    assert RLSTM(r.vocab, **old["arch"]).lm.skip is None


@pytest.mark.parametrize("skip", [False, True])
def test_greedy_decoding_is_the_nn_lstm_argmax_after_each_prefix(skip):
    torch.manual_seed(0)
    lm = CaptionLSTM(40, 24, emb=16, hidden=32, cond_skip=skip).eval()
    cond = torch.randn(7, 24)
    bos, eos = 1, 2
    with torch.no_grad():
        # untrained weights rarely say <eos>: rows should end at various lengths
        lm.out.bias[eos] += 1.0 if skip else 0.5
    got = lm.greedy(cond, bos, eos, max_len=8)
    for b, words in enumerate(got):  # greedy = nn.LSTM's argmax after each prefix, until <eos> or max_len + 1 steps
        seq = [bos]
        for _ in range(9):
            nxt = int(lm.logits(cond[b:b + 1], torch.tensor([seq]))[0, -1].argmax())
            if nxt == eos:
                break
            seq.append(nxt)
        assert words == [t for t in seq[1:] if t != 0]
    assert len({len(w) for w in got}) > 1  # rows finish at different steps, so leaving the batch is exercised
