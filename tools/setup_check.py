#!/usr/bin/python3
"""Checks that tools/setup's package list covers every Debian package whose files a build read.

Usage: tools/setup_check.py BUILD_DIR [--setup FILE] [--verbose]

The files a build read: headers from Ninja's deps log (`ninja -t deps`), the shared libraries of
every ELF program and plugin under BUILD_DIR (`ldd`), and the CMake package config files and
tools that configuring found (the `<Pkg>_DIR` and FILEPATH entries of each CMakeCache.txt under
BUILD_DIR). Each file is mapped to its Debian package with `dpkg -S`. A package is covered when
tools/setup lists it or it is in the dependency closure (Depends, Pre-Depends; the first
alternative of each `a | b`) of the listed packages and of the essential and required packages,
as recorded in /var/lib/dpkg/status. Exit 0 when everything is covered, 1 naming each package
(and files of it the build read) that is not, 2 on bad usage.
"""
import argparse
import os
import re
import subprocess
import sys

DPKG_STATUS = "/var/lib/dpkg/status"


def listed_packages(setup):
    """The package list of a tools/setup script, as the script itself prints it (`--list`)."""
    out = subprocess.run(["bash", setup, "--list"], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"{setup}: --list failed: {out.stderr.strip()}")
    return set(out.stdout.split())


def is_elf(path):
    try:
        with open(path, "rb") as f:
            return f.read(4) == b"\x7fELF"
    except OSError:
        return False


def files_read(build):
    """Absolute paths outside the build tree that the build read, each with how it was found."""
    files = {}
    for root, dirs, names in os.walk(build):
        if ".ninja_deps" in names:
            deps = subprocess.run(["ninja", "-C", root, "-t", "deps"], capture_output=True,
                                  text=True).stdout
            for line in deps.splitlines():
                if line.startswith("    /"):
                    files.setdefault(line.strip(), "header (ninja -t deps)")
        if "CMakeCache.txt" in names:
            for key, kind, value in re.findall(r"^([A-Za-z0-9_]+):(PATH|FILEPATH)=(/.*)$",
                                               open(os.path.join(root, "CMakeCache.txt")).read(),
                                               re.M):
                if kind == "FILEPATH" and os.path.isfile(value):
                    files.setdefault(value, f"CMakeCache.txt {key}")
                elif key.endswith("_DIR") and os.path.isdir(value):
                    for n in os.listdir(value):
                        if n.endswith(".cmake") and re.search(r"[Cc]onfig(Version)?\.cmake$|"
                                                              r"-config(-version)?\.cmake$", n):
                            files.setdefault(os.path.join(value, n), f"find_package {key}")
        for n in names:
            p = os.path.join(root, n)
            if os.path.isfile(p) and not os.path.islink(p) and is_elf(p):
                out = subprocess.run(["ldd", p], capture_output=True, text=True).stdout
                for lib in re.findall(r"(?:=> |^\s+)(/\S+)", out, re.M):
                    files.setdefault(lib, f"ldd {os.path.relpath(p, build)}")
    # The project's own files (the build, and sources such as the out-of-tree example's) are not
    # Debian's.
    own = (os.path.realpath(build) + os.sep,
           os.path.dirname(os.path.dirname(os.path.realpath(__file__))) + os.sep)
    return {f: how for f, how in files.items() if not os.path.realpath(f).startswith(own)}


def aliases(path):
    """Names dpkg may know a file by: as given, resolved, and across the merged-/usr links."""
    names = []
    for p in (path, os.path.realpath(path)):
        names.append(p)
        if p.startswith("/usr/"):
            names.append(p[4:])
        else:
            names.append("/usr" + p)
    return list(dict.fromkeys(names))


def owners(paths):
    """Maps each path to the set of packages owning it (empty when dpkg knows none)."""
    candidates = {p: aliases(p) for p in paths}
    known = {}
    flat = sorted({a for al in candidates.values() for a in al})
    for i in range(0, len(flat), 4000):  # dpkg-query reads its whole database per call
        out = subprocess.run(["dpkg-query", "-S"] + flat[i:i + 4000], capture_output=True,
                             text=True).stdout
        for line in out.splitlines():
            pkgs, _, path = line.partition(": ")
            if path and not pkgs.startswith("diversion"):
                known.setdefault(path, set()).update(p.split(":")[0] for p in pkgs.split(", "))
    return {p: set().union(*(known.get(a, set()) for a in al)) for p, al in candidates.items()}


def installed():
    """Depends/Pre-Depends or-groups, providers of virtual names, and the base packages."""
    depends, provides, base = {}, {}, set()
    for block in open(DPKG_STATUS, encoding="utf-8", errors="replace").read().split("\n\n"):
        f = dict(re.findall(r"^([A-Za-z-]+): (.*)$", block, re.M))
        if "Package" not in f or "install ok installed" not in f.get("Status", ""):
            continue
        name = f["Package"]
        groups = []
        for field in ("Pre-Depends", "Depends"):
            for dep in f.get(field, "").split(","):
                alts = [re.split(r"[\s(]", a.strip())[0].split(":")[0] for a in dep.split("|")]
                alts = [a for a in alts if a]
                if alts:
                    groups.append(alts)
        depends[name] = groups
        for pv in f.get("Provides", "").split(","):
            if pv.strip():
                provides.setdefault(re.split(r"[\s(]", pv.strip())[0], set()).add(name)
        if f.get("Essential") == "yes" or f.get("Priority") == "required":
            base.add(name)
    return depends, provides, base


def closure(roots, depends, provides):
    """Every installed package the roots pull in (first alternative of each or-group)."""
    covered, todo = set(), list(roots)
    while todo:
        p = todo.pop()
        if p in covered:
            continue
        covered.add(p)
        if p not in depends:  # a virtual name: any installed provider satisfies it
            todo.extend(provides.get(p, ()))
        for group in depends.get(p, []):
            first = next((a for a in group if a in depends or a in provides), None)
            if first:
                todo.append(first)
    return covered


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build")
    ap.add_argument("--setup", default=os.path.join(here, "setup"),
                    help="the setup script whose list to check (default: tools/setup)")
    ap.add_argument("--verbose", action="store_true", help="also list the packages read")
    args = ap.parse_args()
    if not os.path.isfile(os.path.join(args.build, "CMakeCache.txt")):
        print(f"{args.build}: not a CMake build folder", file=sys.stderr)
        return 2

    listed = listed_packages(args.setup)
    files = files_read(args.build)
    owner = owners(files)
    depends, provides, base = installed()
    unknown = sorted(listed - set(depends) - set(provides))
    covered = closure(listed | base, depends, provides)

    by_package = {}
    for f, pkgs in owner.items():
        for p in pkgs:
            by_package.setdefault(p, []).append(f)
    unowned = sorted(f for f, pkgs in owner.items() if not pkgs)
    missing = sorted(set(by_package) - covered)

    print(f"setup check: {len(files)} files read by the build, from {len(by_package)} packages; "
          f"{len(listed)} listed in {args.setup}, {len(covered)} covered with dependencies")
    if args.verbose:
        print("packages read: " + " ".join(sorted(by_package)))
    for p in unknown:
        print(f"listed but not installed: {p}")
    for f in unowned:
        print(f"not from any Debian package: {f} ({files[f]})")
    for p in missing:
        examples = sorted(by_package[p])
        shown = ", ".join(f"{f} ({files[f]})" for f in examples[:3])
        more = f" and {len(examples) - 3} more" if len(examples) > 3 else ""
        print(f"not covered by {os.path.basename(args.setup)}: {p}: {shown}{more}")
    if missing or unowned or unknown:
        print(f"setup check: FAILED ({len(missing)} not covered, {len(unowned)} not from Debian, "
              f"{len(unknown)} listed but not installed)")
        return 1
    print("setup check: every package the build read is covered")
    return 0


if __name__ == "__main__":
    sys.exit(main())
