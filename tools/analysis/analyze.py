#!/usr/bin/python3
"""Statistics and figures of a morphodev experiment or suite output folder.

Usage: /usr/bin/python3 analyze.py DIR [--baseline NAME] [--conditions a,b] [--curves a,b] [--out DIR]
Exit codes: 0 ok, 2 bad input (message on stderr).
"""

import sys

from morphodev_analysis.analyze_main import main
from morphodev_analysis.errors import run_main

if __name__ == "__main__":
    sys.exit(run_main(main))
