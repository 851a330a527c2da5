"""No file of the repository cites documents that live outside it.

Usage: stands_alone_test.py SOURCE_DIR BUILD_DIR
The project's facts about the study are in docs/study.md; files point there, never to notes
kept beside the repository.
"""
import os
import re
import sys

# Built from pieces so that this file does not match itself.
OUTSIDE = re.compile("|".join([r"REFERENCE" + r"\.md", r"DESIGN" + r"\.md", r"\.\./" + "shared"]))


def is_build(folder, build):
    """The build folder, or any other CMake build folder inside the source tree."""
    return (os.path.realpath(folder) == build
            or os.path.exists(os.path.join(folder, "CMakeCache.txt")))


def main():
    source, build = (os.path.realpath(p) for p in sys.argv[1:3])
    found = []
    checked = 0
    for root, dirs, names in os.walk(source):
        dirs[:] = [d for d in dirs if d != ".git" and not is_build(os.path.join(root, d), build)]
        for name in names:
            path = os.path.join(root, name)
            try:
                text = open(path, encoding="utf-8").read()
            except (UnicodeDecodeError, OSError):
                continue
            checked += 1
            for number, line in enumerate(text.splitlines(), 1):
                if OUTSIDE.search(line):
                    found.append(f"{os.path.relpath(path, source)}:{number}: {line.strip()[:120]}")
    print(f"{checked} text files checked")
    for line in found:
        print(line)
    assert checked > 100, "too few files: wrong source folder?"
    assert not found, f"{len(found)} lines cite documents outside the repository"


if __name__ == "__main__":
    main()
