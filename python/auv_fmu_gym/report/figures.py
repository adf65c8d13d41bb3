"""The report's figures, drawn with matplotlib (Agg) and returned as PNG bytes for the page to embed."""

from __future__ import annotations

import io

import numpy as np

from auv_fmu_gym.report.flights import Flight, SonarFlight

# One colour per controller across every figure, so that a reader matches them without a legend.
COLOURS = {
    "pid": "tab:brown",
    "pid-tuned": "tab:green",
    "pid-robust": "tab:olive",
    "pair": "tab:blue",
    "e2e": "tab:purple",
    "residual": "tab:cyan",
    "classical": "tab:orange",
    "detour": "tab:pink",
    "learned": "tab:red",
}
DPI = 96


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _png(fig) -> bytes:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=DPI)
    _pyplot().close(fig)
    return buffer.getvalue()


def _path_3d(ax, flights: list[Flight], title: str, equal: bool) -> None:
    """The path and the flights in NED axes, down pointing down; `equal`: metres alike on every axis (a scene's
    spheres stay round), else the shallow test path's depth and sideways offsets stretched to be seen."""
    wp = flights[0].waypoints
    ax.plot(*wp.T, "k--", lw=0.9, marker="o", ms=3, label="path")
    for f in flights:
        t = f.track
        ax.plot(t["x"], t["y"], t["z"], lw=1.4, color=COLOURS.get(f.controller), label=f.controller)
    ax.set(xlabel="north m", ylabel="east m", zlabel="down m", title=title)
    if equal:
        # a cube around everything drawn, so that a thin wall is not stretched to fill its axis
        points = np.vstack([wp, *(np.column_stack([f.track[k] for k in "xyz"]) for f in flights)])
        if len(flights[0].spheres):
            s = flights[0].spheres
            points = np.vstack([points, s[:, :3] - s[:, 3:], s[:, :3] + s[:, 3:]])
        centre = (points.max(axis=0) + points.min(axis=0)) / 2
        half = (points.max(axis=0) - points.min(axis=0)).max() / 2
        ax.set(xlim=(centre[0] - half, centre[0] + half), ylim=(centre[1] - half, centre[1] + half))
        ax.set_zlim(centre[2] - half, centre[2] + half)
        ax.set_box_aspect((1, 1, 1))
    else:
        ax.set_box_aspect((1.0, 0.45, 0.35))
    ax.invert_zaxis()


def _spheres(ax, spheres: np.ndarray) -> None:
    u, v = np.mgrid[0 : 2 * np.pi : 14j, 0 : np.pi : 8j]
    for x, y, z, r in spheres:
        ax.plot_wireframe(
            x + r * np.cos(u) * np.sin(v), y + r * np.sin(u) * np.sin(v), z + r * np.cos(v), color="0.78", lw=0.3
        )


def test_path(flights: list[Flight]) -> bytes:
    """The paper's test path, calm and in its current: each controller's flight in 3D, then e and h against time
    in the current."""
    plt = _pyplot()
    conditions = list(dict.fromkeys(f.condition for f in flights))
    fig = plt.figure(figsize=(13, 8.5))
    for n, condition in enumerate(conditions):
        ax = fig.add_subplot(2, len(conditions), n + 1, projection="3d")
        _path_3d(ax, [f for f in flights if f.condition == condition], condition, equal=False)
        if n == 0:
            ax.legend(fontsize=8, loc="upper left")
    last = [f for f in flights if f.condition == conditions[-1]]
    for n, (signal, name) in enumerate((("e", "cross-track error e m"), ("h", "vertical-track error h m"))):
        ax = fig.add_subplot(2, 2, 3 + n)
        for f in last:
            ax.plot(f.track["time"], f.track[signal], lw=1.0, color=COLOURS.get(f.controller), label=f.controller)
        ax.axhline(0, color="k", lw=0.5)
        ax.set(xlabel="time s", ylabel=name, title=f"{name.split(' m')[0]} ({conditions[-1]})")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    return _png(fig)


def scenes(flights: list[Flight]) -> bytes:
    """The walls and dead ends of the colav test split: the spheres, the path, and each controller's flight."""
    plt = _pyplot()
    conditions = list(dict.fromkeys(f.condition for f in flights))
    columns = 2
    rows = (len(conditions) + columns - 1) // columns
    fig = plt.figure(figsize=(13, 5.6 * rows))
    for n, condition in enumerate(conditions):
        ax = fig.add_subplot(rows, columns, n + 1, projection="3d")
        mine = [f for f in flights if f.condition == condition]
        _spheres(ax, mine[0].spheres)
        _path_3d(ax, mine, condition, equal=True)
        if n == 0:
            ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    return _png(fig)


def sonar(flight: SonarFlight) -> bytes:
    """The sonar over one avoidance: the flight from above with four moments marked (the first clear return, halfway
    to the strongest, the strongest, and 5 s later), and the 15 x 15 grid of closeness at each."""
    plt = _pyplot()
    peak = flight.grids.reshape(len(flight.grids), -1).max(axis=1)
    if not peak.any():
        raise ValueError(f"the sonar saw nothing in {flight.condition}: no avoidance to show")
    strongest = int(np.argmax(peak))
    # a clear return: a quarter of the strongest, since the first ray to touch a sphere reads almost nothing
    first = int(np.argmax(peak >= 0.25 * peak[strongest]))
    later = min(strongest + round(5.0 / flight.step), len(peak) - 1)
    moments = sorted({first, (first + strongest) // 2, strongest, later})
    fig, axes = plt.subplots(1, len(moments) + 1, figsize=(3.2 * (len(moments) + 1), 3.6))
    ax = axes[0]
    xy = flight.track
    ax.plot(flight.waypoints[:, 1], flight.waypoints[:, 0], "k--", lw=0.8, label="path")
    ax.plot(xy[:, 1], xy[:, 0], lw=1.3, color=COLOURS["classical"], label="classical rule")
    for x, y, _, r in flight.spheres:
        ax.add_patch(plt.Circle((y, x), r, color="0.6", alpha=0.4))
    for n, k in enumerate(moments):
        ax.plot(xy[k, 1], xy[k, 0], "o", ms=5, color=f"C{n}")
        ax.annotate(str(n + 1), (xy[k, 1], xy[k, 0]), xytext=(4, 2), textcoords="offset points", fontsize=8)
    ax.set(aspect="equal", xlabel="east m", ylabel="north m", title=f"{flight.condition}, from above")
    ax.set_xlim(xy[:, 1].min() - 25, xy[:, 1].max() + 25)
    image = None
    for n, k in enumerate(moments):
        a = axes[n + 1]
        image = a.imshow(flight.grids[k], origin="lower", vmin=0, vmax=1, cmap="magma")
        a.set_title(f"{n + 1}: t = {flight.step * (k + 1):.1f} s, clearance {flight.clearance[k]:.1f} m", fontsize=8)
        a.set(xticks=[], yticks=[], xlabel="port to starboard")
        if n == 0:
            a.set_ylabel("lowest ray up")
    fig.colorbar(image, ax=list(axes[1:]), shrink=0.8, label="closeness")
    return _png(fig)
