"""The generated "Interaction" section of docs/BENCHMARKS.md and its risk-coverage plot (from interaction.study)."""
from __future__ import annotations

from pathlib import Path
from typing import Dict

from .report import replace_section

BEGIN, END = "<!-- interaction-benchmarks:begin -->", "<!-- interaction-benchmarks:end -->"


def plot(r: Dict, path: Path) -> None:
    """Asked vs wrong-without-asking share of the unambiguous items over the threshold, the chosen one marked."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    path.parent.mkdir(parents=True, exist_ok=True)
    c = r["curve"]
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.plot([100 * x["asked"] for x in c], [100 * x["wrong"] for x in c], "-", color="tab:blue",
            label="calibrated rule, threshold 0..1")
    cal, pap = r["calibrated"], r["paper"]
    ax.plot([100 * cal["asked"]], [100 * cal["wrong_without_asking"]], "o", color="tab:red", ms=8,
            label=f"chosen threshold {r['ask_below']:.3f} (val)")
    ax.plot([100 * pap["asked"]], [100 * pap["wrong_without_asking"]], "s", color="tab:grey", ms=7,
            label="paper's rule (clusters)")
    ax.axhline(2.0, color="tab:red", ls=":", lw=1, label="2 % risk")
    ax.set_xlabel("unambiguous items asked about (%)")
    ax.set_ylabel("wrong without asking (%)")
    ax.set_xlim(0, 100)
    ax.set_ylim(0, None)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Risk-coverage on the benchmark set (given boxes)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def _pc(v: float) -> str:
    return "-" if v != v else f"{100 * v:.1f} %"


def section(r: Dict, command: str, figure: str = "figures/risk_coverage.png") -> str:
    cal, pap = r["calibrated"], r["paper"]
    share = str(r["correction_share"])
    L = [BEGIN, "## Interaction", "",
         f"Benchmark set `{r['dataset']}`, test splits, given boxes: {r['unambiguous_items']} unambiguous expressions "
         f"and {r['ambiguous_items']} ambiguous ones (kind `ambiguous`: they fit several objects; the user means the "
         f"manifest's target). Calibrated rule: ask when the decision's confidence (that acting on the referred object "
         "is right and the expression singles it out: a model on val of its calibrated probability, the margin to the "
         "runner-up, the kind of expression, whether a pick by ordering or the geometry's own pick for a spatial "
         "relation agrees with it, and whether the referent's words fit another object nearly as well without the "
         "robot being sure they do not) is below "
         f"{r['ask_below']:.3f} (`decision.ask_below`, chosen on val), offer the conformal candidate set, ask with the "
         "description the listener brings back to the asked object. Paper's rule: ask when the relational stage's top "
         "cluster holds several objects, ask with the most informative caption. Dialogues are played as the dialogue "
         f"manager plays them; the simulated user corrects in {100 * float(share):.0f} % of its 'no' answers, the "
         "yes/no user never. A question is true when its description, read with the corpus's words and checked on the "
         "scene's ground truth (not by the networks), fits the asked object and no other offered candidate.", "",
         "| measure | calibrated rule | paper's rule | target |", "|---|---|---|---|"]

    def row(name, key, target="", f=_pc, sub=None):
        a = cal[sub][key] if sub else cal[key]
        b = pap[sub][key] if sub else pap[key]
        L.append(f"| {name} | {f(a)} | {f(b)} | {target} |")
    row("unambiguous: first pick right", "first_pick_right")
    row("unambiguous: asked", "asked", "<= 12 %")
    row("unambiguous: right without asking", "right_without_asking", ">= 86 %")
    row("unambiguous: wrong without asking", "wrong_without_asking", "<= 2 %")
    for k, who in ((share, "simulated user"), ("0.0", "yes/no user")):
        if f"user_{k}" not in cal:
            continue
        row(f"ambiguous: asked ({who})", "asked", ">= 98 %" if k == share else "", sub=f"user_{k}")
        row(f"ambiguous: solved ({who})", "solved", "100 %" if k == share else "", sub=f"user_{k}")
        row(f"ambiguous: mean questions, solved trials ({who})", "mean_questions", "<= 1.10" if k == share else "",
            f=lambda v: "-" if v != v else f"{v:.2f}", sub=f"user_{k}")
    row("questions true and unique among the offered candidates", "questions_true", ">= 95 %")
    row("questions with no description (pointing only)", "questions_pointing")
    row("questions the corpus's words cannot read", "questions_unreadable")
    L.append(f"| questions judged | {cal['questions_judged']} | {pap['questions_judged']} | |")
    L += ["", f"![risk-coverage]({figure})", "", "Questions asked on unambiguous items (calibrated rule): " +
          "; ".join(f"\"{q}\"" for q in cal["examples"][:4]) + ".", "", f"Command: `{command}`", "", END]
    return "\n".join(L)


def write(path: Path, text: str) -> None:
    replace_section(path, BEGIN, END, text)
