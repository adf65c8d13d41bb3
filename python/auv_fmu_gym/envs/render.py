"""The picture behind `render_mode="rgb_array"`: the path and the vehicle's trajectory in 3D, drawn by
matplotlib's Agg canvas (no display).

The one module of `envs` outside the core: matplotlib is an optional dependency (the `eval` extra), imported only
when a frame is first drawn, so that the environments run without it until someone asks for a picture.
"""

from __future__ import annotations

import numpy as np


class TrackFigure:
    """One figure, redrawn for every frame (creating a figure per frame costs more than drawing it)."""

    def __init__(self, size: tuple[int, int]):
        try:
            from matplotlib.backends.backend_agg import FigureCanvasAgg
            from matplotlib.figure import Figure
        except ImportError as err:
            raise ImportError(
                f"render_mode='rgb_array' draws with matplotlib, which is not installed ({err}): "
                "pip install 'auv-fmu-gym[eval]'"
            ) from None
        dpi = 80
        figure = Figure(figsize=(size[0] / dpi, size[1] / dpi), dpi=dpi)
        FigureCanvasAgg(figure)
        figure.subplots_adjust(left=0.0, right=1.0, bottom=0.02, top=0.95)
        self.figure = figure
        self.axes = figure.add_subplot(projection="3d")

    def draw(self, waypoints, track, title: str) -> np.ndarray:
        """An HxWx3 uint8 frame of the waypoints (north, east, depth) and the track so far (its last point marked)."""
        ax = self.axes
        ax.cla()
        wp = np.array(waypoints).reshape(-1, 3)
        track = np.array(track)
        ax.plot(wp[:, 0], wp[:, 1], wp[:, 2], "--o", color="tab:gray", markersize=3, linewidth=1, label="path")
        ax.plot(track[:, 0], track[:, 1], track[:, 2], color="tab:blue", linewidth=1.5, label="vehicle")
        ax.scatter(*track[-1], color="tab:red", s=20)
        points = np.vstack([wp, track])
        low, high = points.min(axis=0), points.max(axis=0)
        centre, half = (low + high) / 2, max(float((high - low).max()) / 2, 1.0)
        ax.set_xlim(centre[0] - half, centre[0] + half)
        ax.set_ylim(centre[1] - half, centre[1] + half)
        ax.set_zlim(centre[2] + half, centre[2] - half)  # depth grows downwards
        ax.set_xlabel("north (m)")
        ax.set_ylabel("east (m)")
        ax.set_zlabel("depth (m)")
        ax.set_title(title, fontsize=9)
        ax.legend(loc="upper left", fontsize=8)
        self.figure.canvas.draw()
        return np.asarray(self.figure.canvas.buffer_rgba())[:, :, :3].copy()
