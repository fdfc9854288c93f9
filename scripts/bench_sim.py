"""Benchmark: bare ``mj_step`` vs the full simulation step, measured in one run.

Prints steps per second of the bare and the full step, their ratio, the real-time factor
and the recording overhead (``sled.bench``; the same report as ``sled bench``).

Usage: ``python scripts/bench_sim.py [--json] [--steps N] [--no-recording]``.
"""

from __future__ import annotations

import sys

from sled.cli import main

if __name__ == "__main__":
    sys.exit(main(["bench", *sys.argv[1:]]))
