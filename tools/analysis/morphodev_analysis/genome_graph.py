"""A NEAT genome (schemas/genome.schema.json) as a Graphviz graph."""

import shutil
import subprocess
from pathlib import Path

from .errors import InputError
from .result_files import EXPERIMENT_FILE
from .results import read_json

#: Controller output order of the study (docs/study.md#controller), used when no robot file names them.
STUDY_OUTPUTS = ["arm0", "leg0", "arm1", "leg1", "arm3", "leg3", "arm4", "leg4"]
POSITIVE = "#1f5fa8"
NEGATIVE = "#c0392b"


def _pick(d, *keys, default=None):
    for k in keys:
        if k in d:
            return d[k]
    return default


def read_genome(path):
    """(genome dict, fitness or None, generation or None) from a champion.json or a bare genome."""
    doc = read_json(path)
    if not isinstance(doc, dict):
        raise InputError(path, "/", "expected a JSON object (a champion or a genome)")
    if "genome" in doc:
        genome, pointer = doc["genome"], "/genome"
    else:
        genome, pointer = doc, ""
    if not isinstance(genome, dict):
        raise InputError(path, pointer or "/", "expected a genome object")
    for key in ("neurons", "links"):
        if not isinstance(genome.get(key), list):
            raise InputError(path, f"{pointer}/{key}", "expected an array")
    for i, n in enumerate(genome["neurons"]):
        if not isinstance(n, dict) or "id" not in n:
            raise InputError(path, f"{pointer}/neurons/{i}", "expected an object with an id")
    ids = {n["id"] for n in genome["neurons"]}
    for i, link in enumerate(genome["links"]):
        if not isinstance(link, dict):
            raise InputError(path, f"{pointer}/links/{i}", "expected an object")
        for key, aliases in (("from", ("from", "source", "in")), ("to", ("to", "target", "out"))):
            value = _pick(link, *aliases)
            if value is None:
                raise InputError(path, f"{pointer}/links/{i}", f"missing \"{key}\"")
            if value not in ids:
                raise InputError(path, f"{pointer}/links/{i}/{key}",
                                 f"neuron {value} is not in /neurons")
    return genome, doc.get("fitness"), doc.get("generation")


def joint_names(robot):
    """controlled_joints of a robot document, or None."""
    if isinstance(robot, dict) and isinstance(robot.get("controlled_joints"), list):
        names = robot["controlled_joints"]
        if all(isinstance(n, str) for n in names):
            return names
    return None


def find_joint_names(champion_path, robot_path=None, experiment_path=None):
    """Output names: the robot file's controlled_joints (given, or the experiment's robot)."""
    if robot_path:
        names = joint_names(read_json(robot_path))
        if names is None:
            raise InputError(robot_path, "/controlled_joints", "expected an array of joint names")
        return names
    champion_path = Path(champion_path)
    candidates = [Path(experiment_path)] if experiment_path else [
        champion_path.parent / EXPERIMENT_FILE, champion_path.parent.parent / EXPERIMENT_FILE]
    for exp_path in candidates:
        if not exp_path.is_file():
            continue
        exp = read_json(exp_path)
        robot = exp.get("robot") if isinstance(exp, dict) else None
        if isinstance(robot, dict):
            return joint_names(robot)
        if isinstance(robot, str):
            for base in (exp_path.parent, Path.cwd()):
                p = base / robot
                if p.is_file():
                    return joint_names(read_json(p))
    return None


def _neuron_type(n):
    return str(_pick(n, "type", "kind", default="hidden")).lower()


def to_dot(genome, outputs=None, show_disabled=False, title=None):
    """The Graphviz source: inputs left, outputs right named after joints, weights as edges."""
    neurons = genome["neurons"]
    inputs = [n for n in neurons if _neuron_type(n) == "input"]
    biases = [n for n in neurons if _neuron_type(n) == "bias"]
    outs = [n for n in neurons if _neuron_type(n) == "output"]
    hidden = [n for n in neurons if _neuron_type(n) not in ("input", "bias", "output")]
    if outputs is None or len(outputs) != len(outs):
        outputs = STUDY_OUTPUTS if len(outs) == len(STUDY_OUTPUTS) else [
            f"out{i}" for i in range(len(outs))]
    names = {}
    input_names = ["sine", "bias"] if len(inputs) == 2 and not biases else (
        ["sine"] + [f"input{i}" for i in range(1, len(inputs))])
    for n, name in zip(inputs, input_names):
        names[n["id"]] = name
    for i, n in enumerate(biases):
        names[n["id"]] = "bias" if len(biases) == 1 else f"bias{i}"
    for n, name in zip(outs, outputs):
        names[n["id"]] = name
    for n in hidden:
        names[n["id"]] = f"h{n['id']}"

    links = [l for l in genome["links"] if show_disabled or l.get("enabled", True)]
    max_w = max([abs(float(l.get("weight", 0.0))) for l in links] + [1e-9])

    # Inputs and outputs are one table node each, one port per neuron, so that their order on
    # the page is the genome's (the controller's output order), whatever the crossings.
    port_of = {n["id"]: "inputs" for n in inputs + biases}
    port_of.update({n["id"]: "outputs" for n in outs})

    def end(i, head):
        if i in port_of:
            side = ":w" if head and port_of[i] == "outputs" else (
                ":e" if not head and port_of[i] == "inputs" else "")
            return f"{port_of[i]}:n{i}{side}"
        return f"n{i}"

    def bias_text(n):
        b = n.get("bias")
        return f"<BR/><FONT POINT-SIZE=\"8\">b = {float(b):.2f}</FONT>" if b is not None else ""

    def table(rows, colour):
        cells = "".join(f'<TR><TD PORT="n{n["id"]}" BGCOLOR="{colour}" STYLE="rounded" '
                        f'BORDER="1" CELLPADDING="5">{text}</TD></TR>' for n, text in rows)
        return f'<<TABLE BORDER="0" CELLBORDER="1" CELLSPACING="6">{cells}</TABLE>>'

    lines = ["digraph genome {", "  rankdir=LR; splines=true; nodesep=0.25; ranksep=1.1;",
             '  node [fontname="Helvetica", fontsize=11];',
             '  edge [arrowsize=0.6];']
    if title:
        lines.append(f'  labelloc="t"; label="{title}"; fontname="Helvetica"; fontsize=12;')
    if inputs or biases:
        rows = [(n, names[n["id"]]) for n in inputs + biases]
        lines.append(f"  {{ rank=source; inputs [shape=plaintext, "
                     f"label={table(rows, '#e8e8e8')}]; }}")
    for n in hidden:
        lines.append(f'  n{n["id"]} [label=<{names[n["id"]]}{bias_text(n)}>, '
                     f'shape=circle, style=filled, fillcolor="#fff3c4", fixedsize=false];')
    if outs:
        rows = [(n, f"<B>{names[n['id']]}</B>{bias_text(n)}") for n in outs]
        lines.append(f"  {{ rank=sink; outputs [shape=plaintext, "
                     f"label={table(rows, '#d9ead3')}]; }}")
    for l in links:
        src, dst = _pick(l, "from", "source", "in"), _pick(l, "to", "target", "out")
        w = float(l.get("weight", 0.0))
        enabled = l.get("enabled", True)
        recurrent = bool(l.get("recurrent", False)) or src == dst
        width = 0.4 + 3.6 * abs(w) / max_w
        colour = POSITIVE if w >= 0 else NEGATIVE
        attrs = [f"penwidth={width:.2f}", f'color="{colour}"',
                 f'tooltip="innovation {l.get("innovation", "?")}, weight {w:.3f}"']
        if recurrent:
            attrs += ["style=dashed", "constraint=false"]
        if not enabled:
            attrs = ["penwidth=0.5", 'color="#aaaaaa"', "style=dotted", "constraint=false"]
        lines.append(f"  {end(src, False)} -> {end(dst, True)} [{', '.join(attrs)}];")
    legend = ('<<TABLE BORDER="0" CELLBORDER="0" CELLSPACING="2">'
              f'<TR><TD ALIGN="LEFT"><FONT COLOR="{POSITIVE}">━━</FONT> positive weight</TD>'
              f'<TD ALIGN="LEFT"><FONT COLOR="{NEGATIVE}">━━</FONT> negative weight</TD></TR>'
              '<TR><TD ALIGN="LEFT">width ∝ |weight|</TD>'
              '<TD ALIGN="LEFT">- - - recurrent link</TD></TR>'
              + ('<TR><TD ALIGN="LEFT" COLSPAN="2">dotted grey: disabled</TD></TR>'
                 if show_disabled else "") + '</TABLE>>')
    lines.append(f'  legend [shape=box, style="rounded", color="#bbbbbb", fontsize=9, '
                 f'label={legend}];')
    lines.append("}")
    return "\n".join(lines) + "\n"


def render(dot_text, stem):
    """Writes stem.dot and, with Graphviz's dot, stem.png and stem.pdf; returns the paths."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    dot_path = stem.with_suffix(".dot")
    dot_path.write_text(dot_text, encoding="utf-8")
    exe = shutil.which("dot")
    if exe is None:
        raise RuntimeError("Graphviz's dot not found (install graphviz); wrote " + str(dot_path))
    paths = [dot_path]
    for fmt, extra in (("png", ["-Gdpi=150"]), ("pdf", [])):
        out = stem.with_suffix(f".{fmt}")
        subprocess.run([exe, f"-T{fmt}", *extra, "-o", str(out), str(dot_path)], check=True)
        paths.append(out)
    return paths


def summary(genome):
    """Counts for a caption: neurons by type, enabled links, recurrent links."""
    counts = {}
    for n in genome["neurons"]:
        counts[_neuron_type(n)] = counts.get(_neuron_type(n), 0) + 1
    enabled = [l for l in genome["links"] if l.get("enabled", True)]
    recurrent = [l for l in enabled if l.get("recurrent", False)]
    return counts, len(enabled), len(recurrent)

