"""The numbers the docs quote from the committed evaluation document are the numbers in that document: the
headline table (every mean, interval and paired difference, to the printed digits) and the sentences about the
committed pair, including its pairing against the tuned PID, which the runtime recomputes from the rows."""

import json
import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
# Where the README's summaries of the committed agents and of the delay costs now live.
CLAIMS = "\n".join((ROOT / "docs" / name).read_text() for name in ("RESULTS.md", "COSIM.md"))
EVAL = json.loads((ROOT / "policies" / "eval.json").read_text())
RUNTIME = ROOT / "target" / "release" / "auv-policy-run"
# The docs' names for the document's controller labels.
LABELS = {
    "paper's PID": "pid",
    "tuned PID": "pid-tuned",
    "CT agent + PID elevator": "ct",
    "CT + VT agents (the pair)": "pair",
    "end-to-end agent": "e2e",
}
NUMBER = r"[+-]?\d+\.\d+"


def group(statistics, controller: str, condition: str) -> dict:
    (found,) = [g for g in statistics if g["controller"] == controller and g["condition"] == condition]
    return found


def interval(summary: dict, signed: bool = False, key: str = "mean") -> str:
    f = "{:+.3f}" if signed else "{:.3f}"
    return f"{f.format(summary[key])} [{f.format(summary['ci_low'])}, {f.format(summary['ci_high'])}]"


def table_rows() -> list[list[str]]:
    start = CLAIMS.index("On the standard suite's test split (`policies/eval.md`")
    lines = CLAIMS[start:].splitlines()
    first = next(i for i, line in enumerate(lines) if line.startswith("| controller"))
    rows = []
    for line in lines[first + 2 :]:
        if not line.startswith("|"):
            break
        rows.append([c.strip() for c in line.strip().strip("|").split("|")])
    return rows


def test_the_headline_table_is_the_documents():
    rows = table_rows()
    assert len(rows) == 10
    for name, condition, rms_e, rms_h, d_e, d_h, offset in rows:
        g = group(EVAL["statistics"], LABELS[name], condition)
        where = f"docs/RESULTS.md row {name} / {condition}"
        assert rms_e == interval(g["metrics"]["rms_e"]), where
        assert rms_h == interval(g["metrics"]["rms_h"]), where
        assert offset == f"{g['metrics']['abs_mean_h']['mean']:.3f}", where
        if g["paired"] is None:
            assert d_e == d_h == "", where
        else:
            assert g["paired"]["baseline"] == "pid"
            assert d_e == interval(g["paired"]["metrics"]["rms_e"], True, "mean_diff"), where
            assert d_h == interval(g["paired"]["metrics"]["rms_h"], True, "mean_diff"), where


def quoted(sentence_start: str, count: int) -> list[str]:
    """The first `count` numbers of the docs' text that starts with `sentence_start` (line breaks ignored)."""
    text = " ".join(CLAIMS.split())
    at = text.index(sentence_start)
    return re.findall(NUMBER, text[at:])[:count]


def test_the_sentences_about_the_committed_pair_are_the_documents():
    calm = group(EVAL["statistics"], "pair", "random-calm")["paired"]["metrics"]
    gm = group(EVAL["statistics"], "pair", "random-gauss-markov")["paired"]["metrics"]
    path = group(EVAL["statistics"], "pair", "test-path-calm")["paired"]["metrics"]
    expected = []
    for m in (calm["rms_e"], calm["rms_h"], gm["rms_e"], gm["rms_h"]):
        expected += [f"{m[k]:+.3f}" for k in ("mean_diff", "ci_low", "ci_high")]
    expected += [f"{path['rms_e']['mean_diff']:+.3f}", f"{path['rms_h']['mean_diff']:+.3f}"]
    assert quoted("every one completed: RMS e", 14) == expected


def test_the_pair_against_the_tuned_pid_is_what_the_runtime_computes(tmp_path):
    assert RUNTIME.exists(), f"{RUNTIME} not built: run `make runtime`"
    out = tmp_path / "tuned.json"
    stats = [str(RUNTIME), "stats", "--rows", str(ROOT / "policies" / "eval.json"), "--baseline", "pid-tuned"]
    subprocess.run([*stats, "--json", str(out), "--quiet"], check=True, capture_output=True)
    statistics = json.loads(out.read_text())["statistics"]
    expected = []
    for condition in ("random-calm", "random-gauss-markov"):
        m = group(statistics, "pair", condition)["paired"]["metrics"]
        for name in ("rms_e", "rms_h"):
            expected += [f"{m[name][k]:+.3f}" for k in ("mean_diff", "ci_low", "ci_high")]
    fin = group(statistics, "pair", "random-calm")["paired"]["metrics"]["fin_rms"]["mean_diff"]
    got = quoted("paired on the same scenarios, RMS e", 13)
    assert got[:12] == expected
    assert got[12] == f"{-fin:.3f}", "the fin RMS the pair saves against the tuned PID"


def test_where_the_margins_come_from_is_the_documents():
    def paired(condition, name):
        m = group(EVAL["statistics"], "pair", condition)["paired"]["metrics"][name]
        return [f"{m[k]:+.3f}" for k in ("mean_diff", "ci_low", "ci_high")]

    def mean(controller, name):
        return f"{group(EVAL['statistics'], controller, 'random-calm')['metrics'][name]['mean']:.3f}"

    expected = ["0.5"]
    expected += paired("random-calm", "rms_e_steady") + paired("random-gauss-markov", "rms_e_steady")
    expected += paired("random-calm-on-path", "rms_e_steady") + paired("random-calm", "rms_e_transient")
    expected += [mean("pid-tuned", "rms_e_steady"), mean("pair", "rms_e_steady")]
    assert quoted("Where the pair's margins come from", len(expected)) == expected


@pytest.mark.parametrize("name", sorted(LABELS))
def test_every_label_of_the_table_flew(name):
    assert any(g["controller"] == LABELS[name] for g in EVAL["statistics"])


def test_the_delay_costs_in_the_systems_readme_are_the_experiments():
    """examples/systems/README.md's table of a Jacobi master's cost is experiments/delay-cost's summary."""
    text = (ROOT / "examples" / "systems" / "README.md").read_text()
    summary = json.loads((ROOT / "experiments" / "delay-cost" / "summary.json").read_text())
    rows = {
        (c[0], c[1]): c
        for c in ([x.strip() for x in line.strip().strip("|").split("|")] for line in text.splitlines())
        if len(c) == 9 and c[0] in ("pair", "e2e")
    }
    assert len(rows) == len(summary["cells"]) == 6
    for cell in summary["cells"]:
        name, condition = cell["controller"], cell["condition"]
        _, _, e, d_e, better_e, h, d_h, better_h, ratio = rows[(name, condition)]
        for level, diff, better, metric in ((e, d_e, better_e, "rms_e"), (h, d_h, better_h, "rms_h")):
            d = cell["delayed_minus_ordered"][metric]
            assert level == f"{cell['ordered'][metric]:.3f}", (name, condition, metric)
            if condition.startswith("test-path"):  # one scenario: no interval, no share
                assert (diff, better) == (f"{d['mean_diff']:+.4f}", ""), (name, condition, metric)
            else:
                assert diff == f"{d['mean_diff']:+.4f} [{d['ci_low']:+.4f}, {d['ci_high']:+.4f}]", (name, metric)
                assert better == f"{100 * d['win_rate']:.0f}%", (name, condition, metric)
        assert ratio == f"{cell['delayed_minus_ordered']['fin_variation']['ratio_of_means']:.2f}", (name, condition)


def test_the_docs_quote_the_delay_costs_of_the_experiment():
    summary = json.loads((ROOT / "experiments" / "delay-cost" / "summary.json").read_text())
    cells = {(c["controller"], c["condition"]): c for c in summary["cells"]}

    def d(controller, metric):
        x = cells[(controller, "random-calm")]["delayed_minus_ordered"][metric]
        return x

    pair_e, pair_h, e2e_e = d("pair", "rms_e"), d("pair", "rms_h"), d("e2e", "rms_e")
    ratio = d("e2e", "fin_variation")["ratio_of_means"]
    text = " ".join(CLAIMS.split())
    expected = (
        f"the committed pair loses {pair_e['mean_diff']:+.4f} m [{pair_e['ci_low']:+.4f}, {pair_e['ci_high']:+.4f}] "
        f"RMS e and {pair_h['mean_diff']:+.4f} m [{pair_h['ci_low']:+.4f}, {pair_h['ci_high']:+.4f}] RMS h; the "
        f"end-to-end agent, trained without the delay, {e2e_e['mean_diff']:+.4f} m RMS e and its fins chatter (fin "
        f"variation x{ratio:.2f})"
    )
    assert expected in text, expected
