"""The setup check fails, naming the package, on a copy of tools/setup without a needed package.

Usage: setup_check_fails_test.py SETUP_CHECK SETUP BUILD_DIR PACKAGE
"""
import os
import re
import subprocess
import sys
import tempfile


def main():
    check, setup, build, package = sys.argv[1:5]
    text = open(setup).read()
    block = re.search(r"packages=\((.*?)\)", text, re.S)
    assert block and re.search(rf"(?<![\w.+-]){re.escape(package)}(?![\w.+-])", block.group(1)), \
        f"{setup} does not list {package}"
    shorter = re.sub(rf"(?<![\w.+-]){re.escape(package)}(?![\w.+-])", "", block.group(1))
    with tempfile.TemporaryDirectory() as tmp:
        copy = os.path.join(tmp, "setup")
        with open(copy, "w") as f:
            f.write(text[:block.start(1)] + shorter + text[block.end(1):])
        listed = subprocess.run(["bash", copy, "--list"], capture_output=True, text=True,
                                check=True).stdout.split()
        assert package not in listed and len(listed) > 1, listed
        run = subprocess.run([sys.executable, check, build, "--setup", copy],
                             capture_output=True, text=True)
    print(run.stdout, run.stderr, sep="")
    assert run.returncode == 1, f"expected exit 1, got {run.returncode}"
    assert re.search(rf"^not covered by setup: {re.escape(package)}: ", run.stdout, re.M), \
        f"the output does not name {package}"
    print(f"ok: without {package} the setup check fails and names it")


if __name__ == "__main__":
    main()
