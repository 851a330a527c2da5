#!/usr/bin/python3
"""A champion's network as a Graphviz drawing (dot -Tpng / -Tpdf).

Usage: /usr/bin/python3 network.py CHAMPION.json [--robot ROBOT.json] [--experiment EXP.json]
                                   [--out STEM] [--show-disabled]
Outputs are named after the robot's controlled_joints (the robot file given, or the one of the
experiment.json beside/above the champion), else the study's arm0, leg0, ... order.
Writes STEM.dot, STEM.png, STEM.pdf (default STEM: <champion>_network beside the champion).
Exit codes: 0 ok, 1 Graphviz missing or failing, 2 bad input.
"""

import argparse
import sys
from pathlib import Path

from morphodev_analysis import genome_graph
from morphodev_analysis.errors import InputError, run_main


def main(argv=None):
    """Draws the network; returns the exit code."""
    p = argparse.ArgumentParser(prog="network.py", description=__doc__.splitlines()[0])
    p.add_argument("champion", help="champion.json ({fitness, generation, genome}) or a genome")
    p.add_argument("--robot", help="robot JSON whose controlled_joints name the outputs")
    p.add_argument("--experiment", help="experiment.json whose robot names the outputs")
    p.add_argument("--out", help="output stem (default: <champion>_network beside it)")
    p.add_argument("--show-disabled", action="store_true", help="draw disabled links, dotted")
    args = p.parse_args(argv)
    path = Path(args.champion)
    if not path.is_file():
        raise InputError(path, "/", "no such champion or genome file")
    genome, fitness, generation = genome_graph.read_genome(path)
    names = genome_graph.find_joint_names(path, args.robot, args.experiment)
    counts, enabled, recurrent = genome_graph.summary(genome)
    title = "/".join(path.resolve().parts[-3:])
    if fitness is not None:
        title += f": fitness {float(fitness):.3f} m"
    if generation is not None:
        title += f", generation {generation}"
    title += (f" — {counts.get('hidden', 0)} hidden neurons, {enabled} links"
              f" ({recurrent} recurrent)")
    stem = Path(args.out) if args.out else path.with_name(path.stem + "_network")
    try:
        written = genome_graph.render(genome_graph.to_dot(genome, names, args.show_disabled,
                                                          title), stem)
    except (RuntimeError, OSError) as e:
        print(f"network: {e}", file=sys.stderr)
        return 1
    for w in written:
        print(w)
    return 0


if __name__ == "__main__":
    sys.exit(run_main(main))
