"""Rows of the colav suite as the experiments among obstacles read them: each row's colav figures at the top level
(`flatten`), the (seeds, scenarios) matrices of a metric (`matrix`, `paired`) that `seeds.two_level` takes, and the
Clopper-Pearson interval of a deterministic controller's success rate."""

from __future__ import annotations

from typing import Any

import numpy as np

from auv_fmu_gym.training.run import row_success

# What each flattened row reports (beginner rows have no colav part: success is completion there).
METRICS = (
    "success",
    "collided",
    "collisions",
    "clearance_min",
    "rms_e",
    "rms_h",
    "rms_e_clear",
    "rms_h_clear",
    "time_to_finish",
    "fin_rms",
)


def flatten(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Each row with its colav figures at the top level (the names of METRICS), success as 0/1 (None for a run
    that failed), time to finish None where the path was not finished, the tracking on the clear stretches None
    where there were none."""
    out = []
    for r in rows:
        colav = r.get("colav") or {}
        flat = dict(r)
        flat["success"] = float(row_success(r)) if r.get("error") is None else None
        flat["collided"] = float(colav["collided"]) if colav else 0.0
        flat["collisions"] = float(colav["collisions"]) if colav else 0.0
        flat["clearance_min"] = colav.get("clearance_min")
        for name in ("time_to_finish", "rms_e_clear", "rms_h_clear"):  # absent from rows flown before they were
            value = colav.get(name)
            flat[name] = value if value is not None and np.isfinite(value) else None
        out.append(flat)
    return out


def matrix(rows: list[dict[str, Any]], labels: list[str], condition: str, metric: str) -> np.ndarray:
    """(seeds, scenarios) of `metric` for `labels` on `condition`; a scenario where any label lacks it is dropped."""
    table = {(r["controller"], r["index"]): r.get(metric) for r in rows if r["condition"] == condition}
    indices = sorted({i for (c, i) in table if c == labels[0]})
    keep = [i for i in indices if all(table.get((c, i)) is not None for c in labels)]
    return np.array([[table[(c, i)] for i in keep] for c in labels], float).reshape(len(labels), len(keep))


def paired(rows: list[dict[str, Any]], labels: list[str], baseline: str, condition: str, metric: str) -> np.ndarray:
    """`matrix` of `labels` minus the baseline's on the same scenarios."""
    return matrix(rows, labels, condition, metric) - matrix(rows, [baseline] * len(labels), condition, metric)


def clopper_pearson(k: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """The exact binomial interval of k successes in n."""
    from scipy.stats import beta

    a = (1 - confidence) / 2
    low = 0.0 if k == 0 else float(beta.ppf(a, k, n - k + 1))
    high = 1.0 if k == n else float(beta.ppf(1 - a, k + 1, n - k))
    return low, high
