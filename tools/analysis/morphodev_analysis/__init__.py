"""morphodev results analysis: statistics, figures, replay pictures and network drawings.

Run with Debian's /usr/bin/python3 (numpy, scipy, pandas, matplotlib, graphviz's `dot`).
Entry points are the scripts beside this package: analyze.py, replay.py, network.py.
"""
