"""`./ingress benchmarks`: the grounding figures of docs/BENCHMARKS.md (accuracy, disambiguation, latency)."""
from __future__ import annotations

import argparse
import json
from pathlib import Path


def add_parser(subs) -> str:
    p = subs.add_parser("benchmarks", help="run the grounding benchmarks and rewrite their part of docs/BENCHMARKS.md")
    p.add_argument("--data", default="data/bench", help="benchmark set (rendered here first if missing)")
    p.add_argument("--scenes", type=int, default=300, help="scene indices to draw the test splits from when rendering")
    p.add_argument("--seed", type=int, default=2, help="benchmark set seed (the training corpus uses 1)")
    p.add_argument("--heldout-data", default="data/bench_heldout",
                   help="the same scenes drawn in the held-out look (rendered here first if missing)")
    p.add_argument("--heldout-look", default="heldout", help="the look of --heldout-data (config/corpus.yaml looks)")
    p.add_argument("--out", default="docs/BENCHMARKS.md")
    p.add_argument("--objects", default="5,10,20,50,100")
    p.add_argument("--repeats", type=int, default=15)
    return "benchmarks"


def run(args: argparse.Namespace) -> int:
    from .. import config
    from ..evaluation import report
    from ..evaluation.accuracy import evaluate, format_table
    from ..evaluation import interaction_report
    from ..evaluation.disambiguation import study
    from ..evaluation.interaction import study as interaction_study
    from ..evaluation.latency import offline, over_ros
    from ..grounding.perspective import viewpoints_from_world
    from ..grounding.pipeline import Grounder
    from ..world.looks import check
    heldout_look = check(args.heldout_look, config.load("corpus"))
    data, held_data = Path(args.data), Path(args.heldout_data)
    render = ensure_set(data, args.scenes, args.seed, "standard")
    held_render = ensure_set(held_data, args.scenes, args.seed, heldout_look)
    g = Grounder()
    views = viewpoints_from_world(config.load("world"))
    acc = {}
    for name, method, props in (("ingress (given boxes)", "ingress", "given"),
                                ("s-ingress (given boxes)", "s-ingress", "given"),
                                ("baseline (given boxes)", "baseline", "given"),
                                ("ingress (auto proposals)", "ingress", "auto")):
        acc[name] = evaluate(g, str(data), props, method, viewpoints=views)
        print(format_table(acc[name]), flush=True)
    held = {props: evaluate(g, str(held_data), key, "ingress", viewpoints=views)
            for props, key in (("given boxes", "given"), ("auto proposals", "auto"))}
    for props, res in held.items():
        print(f"[benchmarks] held-out look ({heldout_look}), ingress ({props}):", flush=True)
        print(format_table(res), flush=True)
    dis = study(g, str(data))
    print(f"[benchmarks] disambiguation: INGRESS {dis['ingress']['mean_questions']:.2f}, baseline "
          f"{dis['baseline']['mean_questions']:.2f} questions", flush=True)
    inter = interaction_study(g, str(data))
    print(f"[benchmarks] interaction: unambiguous asked {100 * inter['calibrated']['asked']:.1f} %, wrong without "
          f"asking {100 * inter['calibrated']['wrong_without_asking']:.1f} %", flush=True)
    sizes = [int(v) for v in args.objects.split(",")]
    lat = {"offline": offline(g, sizes, args.repeats), "ros": over_ros(sizes, args.repeats)}
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    report.plots(acc, dis, lat, out.parent / "figures")
    commands = {"benchmark set": render, "held-out look set": held_render,
                "accuracy": f"./ingress eval {data} --proposals given|auto --method ingress|s-ingress|baseline",
                "held-out look accuracy": f"./ingress eval {held_data} --proposals given|auto --method ingress",
                "disambiguation": f"./ingress disambig-sim {data}",
                "latency": f"./ingress bench --objects {args.objects} --repeats {args.repeats}"}
    report.write(out, report.section(acc, dis, lat, commands, str(data), held, str(held_data)))
    interaction_report.plot(inter, out.parent / "figures" / "risk_coverage.png")
    interaction_report.write(out, interaction_report.section(inter, f"./ingress interaction {data}"))
    summary = lambda res: {k: {kk: vv for kk, vv in v.items() if kk != "items"} for k, v in res.items()}  # noqa: E731
    (out.parent / "figures" / "benchmarks.json").write_text(json.dumps(
        {"accuracy": summary(acc), "heldout_look": {"look": heldout_look, "set": str(held_data), **summary(held)},
         "disambiguation": dis, "interaction": inter, "latency": lat}, indent=1))
    print(f"[benchmarks] wrote {out} and {out.parent / 'figures'}")
    return 0


def ensure_set(data: Path, scenes: int, seed: int, look: str) -> str:
    """The command that renders the benchmark scenes (test splits of `seed`) in `look` into `data`; runs it first
    when `data` has no manifest yet."""
    from .. import config
    from ..corpus.dataset import Job, build
    render = (f"./ingress dataset --scenes {scenes} --seed {seed} --splits testA,testB --look {look} --out {data} "
              "--workers 2")
    if not (data / "manifest.jsonl").exists():
        print(f"[benchmarks] rendering the benchmark set: {render}")
        data.mkdir(parents=True, exist_ok=True)
        build(Job(str(data), seed, config.load("world"), config.load("corpus"), look=look), scenes, workers=2,
              splits=["testA", "testB"])
    return render
