"""Collision avoidance through FMPy: the FMU's sonar against an independent numpy sonar (exact) and the authors' 1 m
march, its frame (rows from the lowest ray up, columns from port), the drawn levels against every rule of the
model, the pooled observation, and the PID path follower in the fixed scenarios of configs/scenarios.toml."""

import itertools
import math
import re
import tomllib
from pathlib import Path

import numpy as np
import pytest

from auv_fmu_gym.fmu import FmuError, FmuInstance
from auv_fmu_gym.fmu.reference_sonar import RANGE, RAYS, exact, march

ROOT = Path(__file__).resolve().parents[2]
SONAR = [f"sonar.closeness[{k}]" for k in range(1, RAYS * RAYS + 1)]
COLAV = [f"obs_colav[{k}]" for k in range(1, 79)]


def parse(spheres: str) -> np.ndarray:
    """`"x,y,z,r; ..."` as rows (x, y, z, r)."""
    return np.array([[float(v) for v in s.split(",")] for s in spheres.split(";") if s.strip()]).reshape(-1, 4)


def text(spheres: np.ndarray) -> str:
    return "; ".join(",".join(repr(float(v)) for v in s) for s in spheres)


def scene(rng: np.random.Generator):
    """A random pose and up to 6 spheres around and ahead of it, none holding the vehicle."""
    p = rng.uniform(-20, 20, 3)
    psi, theta, phi = rng.uniform(-math.pi, math.pi), rng.uniform(-0.7, 0.7), rng.uniform(-0.5, 0.5)
    spheres = []
    for _ in range(rng.integers(1, 7)):
        r = rng.uniform(0.5, 8.0)
        # mostly within the fan, some behind or beyond the range (the culling must drop them, not the answer)
        a, b = psi + rng.uniform(-1.6, 1.6), theta + rng.uniform(-1.6, 1.6)
        d = rng.uniform(r + 0.5, 32.0)
        spheres.append([*(p + d * np.array([math.cos(a) * math.cos(b), math.sin(a) * math.cos(b), -math.sin(b)])), r])
    return p, psi, theta, phi, np.array(spheres)


def read_sonar(model, p, psi, theta, phi, spheres, extra=None) -> np.ndarray:
    """The FMU's readings at the initial pose (computed at fmi2ExitInitializationMode)."""
    inst = FmuInstance(model, [], SONAR)
    try:
        values = {
            "start.align_to_path": False,
            **{f"start.{a}": float(v) for a, v in zip("xyz", p, strict=True)},
            "start.phi": phi,
            "start.theta": theta,
            "start.psi": psi,
            "obstacles": text(spheres),
            **(extra or {}),
        }
        inst.reset(values)
        return inst.outputs.copy()
    finally:
        inst.close()


@pytest.fixture(scope="module")
def scenes(model):
    rng = np.random.default_rng(28)
    out = []
    for _ in range(60):
        s = scene(rng)
        out.append((s, read_sonar(model, *s)))
    return out


def test_the_sonar_is_an_exact_ray_sphere_intersection_in_the_documented_frame(scenes):
    hits = 0
    for (p, psi, theta, _, spheres), fmu in scenes:
        ours = exact(p, psi, theta, spheres)
        np.testing.assert_allclose(fmu, ours, rtol=0, atol=1e-12)
        hits += int(np.count_nonzero(ours))
    assert hits > 1000, "the scenes must put returns on many rays"


@pytest.mark.slow  # the authors' one-metre march over every scene (12 s): make test's, not make check's
def test_against_the_authors_one_metre_march(scenes):
    """The authors march each ray in 1 m steps. Where the march hits, the exact reading is never below it, and at most
    one step (1/25) above it unless the march stepped over a nearer chord shorter than a step and hit a farther
    sphere; those rays, and the rays where it hits nothing, agree with a 0.01 m march (to a hundredth of a step)."""
    hit_rays = stepped_over = missed_returns = 0
    for (p, psi, theta, _, spheres), fmu in scenes:
        coarse = march(p, psi, theta, spheres, 1.0)
        fine = march(p, psi, theta, spheres, 0.01)
        hit = coarse > 0
        diff = fmu - coarse
        assert np.all(diff[hit] >= -1e-12), diff[hit].min()
        within = hit & (diff <= 1 / RANGE + 1e-12)
        hit_rays += int(within.sum())
        over = hit & ~within
        stepped_over += int(over.sum())
        missed_returns += int(np.count_nonzero(fmu[~hit]))
        rest = ~within
        np.testing.assert_allclose(fmu[rest], fine[rest], rtol=0, atol=0.01 / RANGE + 1e-12)
    # the march reads low where it hits, and it loses returns: grazing chords missed outright, and nearer
    # spheres stepped over
    assert hit_rays > 1000 and missed_returns > 0 and stepped_over > 0, (hit_rays, missed_returns, stepped_over)


@pytest.mark.parametrize("d", [2.0, 7.5, 20.0])
def test_a_sphere_dead_ahead_reads_one_minus_its_distance_in_the_centre_ray(model, d):
    psi, theta = 0.4, -0.2
    ahead = np.array([math.cos(psi) * math.cos(theta), math.sin(psi) * math.cos(theta), -math.sin(theta)])
    p = np.array([3.0, -2.0, 5.0])
    r = 3.0
    fmu = read_sonar(model, p, psi, theta, 0.0, np.array([[*(p + (d + r) * ahead), r]]))
    centre = RAYS * (RAYS // 2) + RAYS // 2
    assert fmu[centre] == pytest.approx(1 - d / RANGE, abs=1e-12)
    assert fmu.argmax() == centre


def rows_and_columns(readings: np.ndarray) -> tuple[float, float]:
    """The mean row and column (1-based, weighted by closeness) of the returns."""
    grid = readings.reshape(RAYS, RAYS)
    j, i = np.nonzero(grid)
    w = grid[j, i]
    return float(np.average(j + 1, weights=w)), float(np.average(i + 1, weights=w))


def test_pitching_up_moves_returns_to_lower_rows_and_turning_to_starboard_to_port_columns(model):
    sphere = np.array([[15.0, 0.0, 0.0, 3.0]])
    level = rows_and_columns(read_sonar(model, np.zeros(3), 0.0, 0.0, 0.0, sphere))
    assert level == pytest.approx((8.0, 8.0))
    up = rows_and_columns(read_sonar(model, np.zeros(3), 0.0, 0.3, 0.0, sphere))
    starboard = rows_and_columns(read_sonar(model, np.zeros(3), 0.3, 0.0, 0.0, sphere))
    assert up[0] < level[0] - 1 and up[1] == pytest.approx(8.0)
    assert starboard[1] < level[1] - 1 and starboard[0] == pytest.approx(8.0)
    # a sphere below the vehicle (down is +z) shows in the lower rows; one to starboard (+y) in the right columns
    below = rows_and_columns(read_sonar(model, np.zeros(3), 0.0, 0.0, 0.0, np.array([[12.0, 0.0, 8.0, 3.0]])))
    right = rows_and_columns(read_sonar(model, np.zeros(3), 0.0, 0.0, 0.0, np.array([[12.0, 8.0, 0.0, 3.0]])))
    assert below[0] < 8 and right[1] > 8


def test_the_pooled_observation_is_the_sonar_max_pooled_in_2x2_blocks(model, scenes):
    (p, psi, theta, phi, spheres), _ = next(((s, f) for s, f in scenes if f.max() > 0.3))
    inst = FmuInstance(model, [], SONAR + COLAV)
    try:
        inst.reset(
            {
                "start.align_to_path": False,
                **{f"start.{a}": float(v) for a, v in zip("xyz", p, strict=True)},
                "start.psi": psi,
                "start.theta": theta,
                "start.phi": phi,
                "obstacles": text(spheres),
            }
        )
        for _ in range(23):  # past two sonar updates, from another pose
            inst.step(0.1)
        sonar, colav = inst.outputs[:225], inst.outputs[225:]
    finally:
        inst.close()
    padded = np.zeros((16, 16))
    padded[:15, :15] = sonar.reshape(RAYS, RAYS)
    pooled = padded.reshape(8, 2, 8, 2).max(axis=(1, 3)).reshape(-1)
    np.testing.assert_array_equal(colav[14:], np.clip(pooled, -1, 1))
    assert np.all(np.abs(colav) <= 1)


def path_of(text_: str) -> np.ndarray:
    return parse(text_.replace(";", ",0;") + ",0")[:, :3] if text_ else np.zeros((0, 3))


def point_at(waypoints: np.ndarray, s: float) -> np.ndarray:
    lengths = np.linalg.norm(np.diff(waypoints, axis=0), axis=1)
    starts = np.concatenate([[0.0], np.cumsum(lengths)])
    k = min(int(np.searchsorted(starts, s, side="right")) - 1, len(lengths) - 1)
    return waypoints[k] + (waypoints[k + 1] - waypoints[k]) * np.clip((s - starts[k]) / lengths[k], 0, 1)


def arc_length(waypoints: np.ndarray, c: np.ndarray) -> float:
    """The arc length of the path's point nearest `c`."""
    best, at, start = math.inf, 0.0, 0.0
    for a, b in itertools.pairwise(waypoints):
        seg = float(np.linalg.norm(b - a))
        t = float(np.clip((c - a) @ (b - a) / seg**2, 0, 1))
        d = float(np.linalg.norm(a + t * (b - a) - c))
        if d < best:
            best, at = d, start + t * seg
        start += seg
    return at


def distance_to_path(waypoints: np.ndarray, c: np.ndarray) -> float:
    best = math.inf
    for a, b in itertools.pairwise(waypoints):
        t = np.clip((c - a) @ (b - a) / ((b - a) @ (b - a)), 0, 1)
        best = min(best, float(np.linalg.norm(a + t * (b - a) - c)))
    return best


@pytest.mark.parametrize("level", [1, 2, 3])
def test_drawn_levels_obey_every_rule_of_the_model(model, level):
    inst = FmuInstance(model, [], [])
    counts: set[int] = set()
    try:
        for seed in range(25):
            inst.reset(
                {
                    "waypoints": "",
                    "path_generator": "colav",
                    "n_waypoints": 7,
                    "path_seed": 1000 + seed,
                    "obstacle.level": level,
                    "obstacle.seed": seed,
                }
            )
            path_text, spheres_text = inst.get(["path", "obstacles_in_use"])
            waypoints = parse(path_text.replace(";", ",0;") + ",0")[:, :3]
            spheres = parse(spheres_text)
            lengths = np.linalg.norm(np.diff(waypoints, axis=0), axis=1)
            length = lengths.sum()
            np.testing.assert_allclose(lengths, 50.0, rtol=1e-12)
            counts.add(len(spheres))
            c, r = spheres[:, :3], spheres[:, 3]
            assert np.all((r >= 4.0) & (r <= 10.0)), r
            # clear of the path's end and of each other
            assert np.all(np.linalg.norm(c - waypoints[-1], axis=1) > r + 5)
            gaps = np.linalg.norm(c[:, None] - c[None], axis=2) - r[:, None] - r[None] - 5
            assert np.all(gaps[~np.eye(len(r), dtype=bool)] > 0)
            # the first on the path at half its length, the second (if any) at a third
            np.testing.assert_allclose(c[0], point_at(waypoints, length / 2), atol=1e-9)
            on_path = [distance_to_path(waypoints, x) < 1e-9 for x in c]
            if level == 1:
                assert len(spheres) in (1, 2)
                if len(spheres) == 2:
                    np.testing.assert_allclose(c[1], point_at(waypoints, length / 3), atol=1e-9)
            else:
                assert len(spheres) == (3 if level == 2 else 8)
                assert all(on_path[:3]), on_path
            # on-path spheres between a third and two thirds of the length; the others offset within r + 10 per
            # axis of such a point
            ss = np.linspace(length / 3, 2 * length / 3, 3001)  # 3.3 cm apart
            points = np.array([point_at(waypoints, s) for s in ss])
            for x, rad, on in zip(c, r, on_path, strict=True):
                if on:
                    assert length / 3 - 1e-9 <= arc_length(waypoints, x) <= 2 * length / 3 + 1e-9, x
                else:
                    assert np.abs(points - x).max(axis=1).min() <= rad + 10 + 0.04, (x, rad)
    finally:
        inst.close()
    # (the second intermediate sphere is dropped only where the path doubles back: seldom, none in these 25)
    assert counts <= {1, 2} if level == 1 else len(counts) == 1


def test_an_impossible_level_is_refused_naming_it(model):
    inst = FmuInstance(model, [], [])
    try:
        # a 2 m path leaves no room for a sphere clear of its end
        with pytest.raises(FmuError, match=re.escape("obstacle.level = 2 (proficient)")):
            inst.reset({"waypoints": "0,0,0; 2,0,0", "obstacle.level": 2})
        with pytest.raises(FmuError, match="obstacles: sphere 1"):
            inst.reset({"obstacles": "1,2,3"})
    finally:
        inst.close()


def fixed_scenes() -> dict[str, dict]:
    suites = tomllib.loads((ROOT / "configs" / "scenarios.toml").read_text())
    return {c["name"]: c for c in suites["colav"]["conditions"] if c["path"] in ("test", "given")}


def fly_pid(model, condition: dict, stop: float) -> tuple[bool, int, float, bool]:
    """The PID path follower on a fixed scenario: (collided, entries, least clearance, path complete)."""
    inst = FmuInstance(
        model, [], ["collision.clearance_min"], ["collision.occurred", "path_complete"], int_outputs=["collision.count"]
    )
    try:
        values = {"obstacles": condition["obstacles"]}
        if condition["path"] == "given":
            values["waypoints"] = condition["waypoints"]
        if condition["current"] == "test":
            values["current.model"] = "constant"
        inst.reset(values)
        while inst.time < stop and not inst.bool_outputs[1]:
            inst.step(0.1)
        return bool(inst.bool_outputs[0]), int(inst.int_outputs[0]), float(inst.outputs[0]), bool(inst.bool_outputs[1])
    finally:
        inst.close()


def test_the_pid_path_follower_collides_in_the_test_sphere_and_the_closed_dead_end_not_in_the_open_one(model):
    scenes = fixed_scenes()
    assert set(scenes) == {"test-sphere", "test-sphere-current", "horizontal", "vertical", "deadend", "deadend-closed"}
    for name in ("test-sphere", "deadend-closed", "horizontal", "vertical"):
        collided, entries, least, _ = fly_pid(model, scenes[name], 200.0)
        assert collided and entries >= 1 and least < 0, (name, collided, entries, least)
    # the authors' cup has gaps wider than the safety sphere: the path's one lets the PID through
    collided, entries, least, complete = fly_pid(model, scenes["deadend"], 200.0)
    assert not collided and entries == 0 and 0 < least < 3, least
    assert complete


def test_the_scenes_example_flies_and_draws(fmu_path, tmp_path):
    """examples/colav_scenes.py: the vertical wall by both controllers, and its figure."""
    import json
    import subprocess
    import sys

    out = subprocess.run(
        [
            sys.executable,
            str(ROOT / "examples" / "colav_scenes.py"),
            fmu_path,
            "--scene",
            "vertical",
            "--out",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    report = json.loads(out)["vertical"]
    assert report["PID path follower"]["collisions"] == 1
    assert report["avoidance rule"] == {
        "complete": True,
        "collisions": 0,
        "clearance_min_m": pytest.approx(2.862, abs=1e-3),
    }
    assert (tmp_path / "colav-vertical.png").stat().st_size > 10_000
