"""Plugins link only the SDK.

For every library given as TARGET=PATH: the targets TARGET links (its link closure, followed
through every linked target's link interface, written at configure time to the closure file as
"TARGET=lib,lib,...") must not include the core; and no symbol of the library, defined or
undefined (nm, full and dynamic tables), may be one the core defines as its own code: a strong
symbol (T, D, B, R) of libmorphodev_core.a in namespace morphodev. The SDK is header-only, so
its functions are inline (weak, W) in the core and in plugins alike; a strong core symbol in a
plugin is core code linked in, an undefined one is a core function the plugin expects from the
program.

Usage: plugin_links_test.py NM CORE_ARCHIVE CLOSURE_FILE pass|fail TARGET=PATH...
"pass": no library may break the rule; "fail": every library must be caught on both counts.
"""
import subprocess
import sys


def symbols(nm, path, *flags):
    out = subprocess.run([nm, "-C", *flags, path], capture_output=True, text=True, check=True)
    rows = []
    for line in out.stdout.splitlines():
        parts = line.split(None, 2) if not line.startswith(" ") else ["", *line.split(None, 1)]
        if len(parts) == 3:
            rows.append((parts[1], parts[2]))
    return rows


def main():
    nm, archive, closure_file, expect, *libraries = sys.argv[1:]
    core = {name for kind, name in symbols(nm, archive, "--defined-only")
            if kind in "TDBR" and name.startswith("morphodev::")}
    closures = {}
    for line in open(closure_file, encoding="utf-8"):
        target, _, linked = line.strip().partition("=")
        closures[target] = [x for x in linked.split(",") if x]
    caught = {}
    for entry in libraries:
        target, path = entry.split("=", 1)
        problems = [f"links {x}" for x in closures.get(target, [])
                    if x in ("morphodev_core", "morphodev::core")]
        found = sorted({name for flags in ((), ("-D",))
                        for _, name in symbols(nm, path, *flags) if name in core})
        problems += [f"core symbol: {name}" for name in found[:5]]
        if len(found) > 5:
            problems.append(f"... and {len(found) - 5} more core symbols")
        caught[target] = problems
    if expect == "pass":
        bad = {t: p for t, p in caught.items() if p}
        for target, problems in bad.items():
            print(f"{target}: " + "; ".join(problems))
        print(f"{len(caught)} libraries, {len(core)} core symbols; "
              f"{len(bad)} break the rule")
        return 1 if bad else 0
    missed = [t for t, p in caught.items()
              if not any(x.startswith("links ") for x in p)
              or not any(x.startswith("core symbol") for x in p)]
    for target, problems in caught.items():
        print(f"{target}: caught: " + "; ".join(problems))
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
