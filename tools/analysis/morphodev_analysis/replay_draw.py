"""3-D pictures of a trajectory: a strip of snapshots (paper Fig. 1) and an animated GIF."""

import importlib.util
import shutil

import numpy as np
import matplotlib.pyplot as plt
from matplotlib import animation
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from . import trajectory

GROUND_CELL = 0.1  # m, the checkerboard's square
ELEVATION = 22.0  # degrees, camera above the ground
AZIMUTH = -60.0  # degrees, camera around the vertical


class Scene:
    """Everything fixed over a trajectory: bodies, colours, the camera's window size."""

    def __init__(self, df):
        self.df = df
        self.times = np.array(sorted(df["time"].unique()), dtype=float)
        self.main = trajectory.main_body(df)
        names = list(dict.fromkeys(df["body"]))
        limbs = [n for n in names if n != self.main]
        cmap = plt.get_cmap("viridis")
        self.colours = {n: cmap(0.25 + 0.6 * i / max(len(limbs) - 1, 1))
                        for i, n in enumerate(limbs)}
        self.colours[self.main] = "#c0504d"
        span = 0.0
        top = 0.0
        for _, frame in df.groupby("time"):
            corners = np.vstack([trajectory.box_corners(r) for _, r in frame.iterrows()])
            span = max(span, np.ptp(corners[:, 0]), np.ptp(corners[:, 1]))
            top = max(top, corners[:, 2].max())
        self.half = 0.5 * max(span, top) * 1.25 + 0.02
        self.ztop = max(1.15 * top, 0.05)
        self.track = df[df["body"] == self.main][["time", "x", "y"]].to_numpy(dtype=float)

    @staticmethod
    def caption(t, x):
        """The text under a snapshot: time and forward position of the main body."""
        return f"t = {t:.1f} s   x = {x:.2f} m"

    def frame(self, t):
        """Rows of the step nearest to time t."""
        nearest = self.times[np.argmin(np.abs(self.times - t))]
        return self.df[self.df["time"] == nearest], nearest

    def draw(self, ax, t, caption=True):
        """Draws the robot at time t on ax (a 3-D axes), camera centred on the main body."""
        frame, t = self.frame(t)
        main = frame[frame["body"] == self.main].iloc[0]
        cx, cy, h = float(main["x"]), float(main["y"]), self.half
        ax.cla()
        self._ground(ax, cx, cy, h)
        past = self.track[(self.track[:, 0] <= t + 1e-9) & (np.abs(self.track[:, 1] - cx) <= h)
                          & (np.abs(self.track[:, 2] - cy) <= h)]
        if len(past) > 1:
            ax.plot(past[:, 1], past[:, 2], np.full(len(past), 1e-4), color="#555555",
                    linewidth=1.0, linestyle="--", zorder=1)
        # Painter's order: bodies far from the camera first, all above the ground.
        ax.computed_zorder = False
        e, a = np.radians(ELEVATION), np.radians(AZIMUTH)
        eye = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
        rows = sorted((r for _, r in frame.iterrows()),
                      key=lambda r: float(np.dot([r["x"], r["y"], r["z"]], eye)))
        for k, row in enumerate(rows):
            poly = Poly3DCollection(trajectory.box_faces(row), facecolor=self.colours[row["body"]],
                                    edgecolor="black", linewidth=0.3, alpha=0.95, zorder=2 + k)
            ax.add_collection3d(poly)
        ax.set_xlim(cx - h, cx + h)
        ax.set_ylim(cy - h, cy + h)
        ax.set_zlim(0, self.ztop)
        ax.set_box_aspect((1, 1, self.ztop / (2 * h)), zoom=1.4)
        ax.view_init(elev=ELEVATION, azim=AZIMUTH)
        ax.set_axis_off()
        if caption:
            ax.text2D(0.5, 0.97, self.caption(t, cx), transform=ax.transAxes, ha="center",
                      va="top", fontsize=8)
        return t

    @staticmethod
    def _ground(ax, cx, cy, h):
        c = GROUND_CELL
        i0, i1 = int(np.floor((cx - h) / c)), int(np.ceil((cx + h) / c))
        j0, j1 = int(np.floor((cy - h) / c)), int(np.ceil((cy + h) / c))
        squares, colours = [], []
        for i in range(i0, i1):
            for j in range(j0, j1):
                x0, x1 = max(i * c, cx - h), min((i + 1) * c, cx + h)
                y0, y1 = max(j * c, cy - h), min((j + 1) * c, cy + h)
                if x1 <= x0 or y1 <= y0:
                    continue
                squares.append([(x0, y0, 0), (x1, y0, 0), (x1, y1, 0), (x0, y1, 0)])
                colours.append("#e6e6e6" if (i + j) % 2 == 0 else "#c8c8c8")
        ax.add_collection3d(Poly3DCollection(squares, facecolors=colours, edgecolor="none",
                                             zorder=0))


def strip(scene, times, out_dir, stem):
    """A row of snapshots at the given times, saved as stem.png and stem.pdf."""
    n = len(times)
    fig = plt.figure(figsize=(2.0 * n, 1.55))
    for k, t in enumerate(times):
        ax = fig.add_axes([k / n, 0.02, 1.0 / n, 1.2], projection="3d")
        t_drawn = scene.draw(ax, t, caption=False)
        main = scene.frame(t_drawn)[0]
        x = float(main[main["body"] == scene.main]["x"].iloc[0])
        fig.text((k + 0.5) / n, 0.17, scene.caption(t_drawn, x), ha="center", va="top",
                 fontsize=8)
    fig.text(0.5, 0.0, f"ground squares {GROUND_CELL * 100:.0f} cm; dashed: path of the "
                         f"{scene.main}", ha="center", va="bottom", fontsize=7, color="#444444")
    paths = []
    for ext in ("png", "pdf"):
        path = out_dir / f"{stem}.{ext}"
        fig.savefig(path, dpi=200, bbox_inches=fig.bbox_inches)  # the page, not the 3-D boxes
        paths.append(path)
    plt.close(fig)
    return paths


def gif_writer(fps):
    """Pillow's GIF writer when python3-pil is installed, else ImageMagick's, else None."""
    if importlib.util.find_spec("PIL") is not None:
        return animation.PillowWriter(fps=fps)
    if shutil.which("convert") or shutil.which("magick"):
        return animation.ImageMagickWriter(fps=fps)
    return None


def gif(scene, out_path, fps):
    """The whole evaluation as an animated GIF, one frame per step; None if no writer exists."""
    writer = gif_writer(fps)
    if writer is None:
        return None
    fig = plt.figure(figsize=(4.8, 3.6))
    ax = fig.add_subplot(1, 1, 1, projection="3d")
    fig.subplots_adjust(left=0, right=1, top=1, bottom=0.06)

    def update(k):
        scene.draw(ax, scene.times[k])
        return []

    anim = animation.FuncAnimation(fig, update, frames=len(scene.times), blit=False)
    anim.save(out_path, writer=writer, dpi=100)
    plt.close(fig)
    return out_path
