"""Shared helpers of the analysis tests: where the tools are and how to run them."""

import csv
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

SOURCE_DIR = Path(os.environ.get("MORPHODEV_SOURCE_DIR", Path(__file__).resolve().parents[2]))
TOOLS = SOURCE_DIR / "tools" / "analysis"
PYTHON = "/usr/bin/python3"


def run_tool(script, *args):
    """Runs tools/analysis/<script> with Debian's python; returns the CompletedProcess."""
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONDONTWRITEBYTECODE="1")
    return subprocess.run([PYTHON, str(TOOLS / script), *map(str, args)], capture_output=True,
                          text=True, env=env, timeout=600)


def read_rows(path):
    """A CSV table of the analysis as {condition: row}."""
    with open(path, encoding="utf-8") as f:
        return {r["condition"]: r for r in csv.DictReader(f)}


def assert_non_empty_file(case, path):
    """The file exists and is not empty."""
    path = Path(path)
    case.assertTrue(path.is_file(), f"{path} not written")
    case.assertGreater(path.stat().st_size, 0, f"{path} is empty")


def assert_image(case, path):
    """A non-empty PNG, PDF or GIF whose first bytes say so."""
    assert_non_empty_file(case, path)
    magic = {".png": b"\x89PNG", ".pdf": b"%PDF", ".gif": b"GIF8"}[Path(path).suffix]
    case.assertEqual(Path(path).read_bytes()[:4], magic, f"{path} is not a {Path(path).suffix}")


class TempDirCase(unittest.TestCase):
    """A test class with one temporary folder shared by its tests (self.tmp / cls.tmp)."""

    @classmethod
    def setUpClass(cls):
        cls._tmp = tempfile.TemporaryDirectory(prefix="morphodev-analysis-")
        cls.tmp = Path(cls._tmp.name)

    @classmethod
    def tearDownClass(cls):
        cls._tmp.cleanup()


sys.path.insert(0, str(TOOLS))
