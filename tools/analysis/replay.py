#!/usr/bin/python3
"""Pictures of one evaluation from a trajectory CSV (`morphodev evaluate --trajectory FILE`).

Usage: /usr/bin/python3 replay.py TRAJECTORY.csv [--times 0,0.5,1] [--frames 6] [--out DIR]
                                  [--fps N] [--no-gif]
Writes DIR/<stem>_strip.png/.pdf (snapshots, time under each) and DIR/<stem>.gif.
Exit codes: 0 ok, 2 bad input (message on stderr).
"""

import argparse
import sys
from pathlib import Path

import numpy as np

from morphodev_analysis import style
from morphodev_analysis.errors import InputError, run_main


def main(argv=None):
    """Draws the strip and the GIF; returns the exit code."""
    p = argparse.ArgumentParser(prog="replay.py", description=__doc__.splitlines()[0])
    p.add_argument("trajectory", help="trajectory CSV: time,body,x,y,z,qw,qx,qy,qz,sx,sy,sz")
    p.add_argument("--times", help="comma-separated snapshot times in s (default: evenly spaced)")
    p.add_argument("--frames", type=int, default=6, help="snapshots when --times is not given")
    p.add_argument("--out", help="output folder (default: the trajectory's folder)")
    p.add_argument("--fps", type=float, help="GIF frames per second (default: real time)")
    p.add_argument("--no-gif", action="store_true", help="skip the animated GIF")
    args = p.parse_args(argv)
    path = Path(args.trajectory)
    if not path.is_file():
        raise InputError(path, "/", "no such trajectory file")
    style.apply()
    from morphodev_analysis import replay_draw, trajectory

    df = trajectory.read_trajectory(path)
    scene = replay_draw.Scene(df)
    t0, t1 = scene.times[0], scene.times[-1]
    if args.times:
        try:
            times = [float(t) for t in args.times.split(",") if t.strip()]
        except ValueError:
            raise InputError("--times", "/", f"expected numbers separated by commas, got "
                                             f"{args.times}") from None
        outside = [t for t in times if t < t0 - 1e-9 or t > t1 + 1e-9]
        if outside or not times:
            raise InputError("--times", "/", f"expected times within the trajectory's "
                                             f"{t0:g}..{t1:g} s")
    else:
        if args.frames < 1:
            raise InputError("--frames", "/", "expected at least 1")
        times = list(np.linspace(t0, t1, args.frames))
    out_dir = Path(args.out) if args.out else path.parent
    out_dir.mkdir(parents=True, exist_ok=True)
    written = replay_draw.strip(scene, times, out_dir, f"{path.stem}_strip")
    if not args.no_gif:
        steps = np.diff(scene.times)
        fps = args.fps or (min(30.0, 1.0 / np.median(steps)) if len(steps) else 10.0)
        gif = replay_draw.gif(scene, out_dir / f"{path.stem}.gif", fps)
        if gif is None:
            print("replay: no GIF writer (install python3-pil or ImageMagick); GIF skipped",
                  file=sys.stderr)
        else:
            written.append(gif)
    for w in written:
        print(w)
    return 0


if __name__ == "__main__":
    sys.exit(run_main(main))
