"""Benchmark: bare ``mj_step`` vs the full simulation step, measured in one run.

Prints steps per second of the bare and the full step, their ratio, the real-time factor
and the recording overhead (``sled.bench``; the same report as ``sled bench``).

Usage: ``python scripts/bench_sim.py [--json] [--steps N] [--no-recording]``.
"""

from __future__ import annotations

import argparse
import json
import sys

from sled.bench import bench, bench_recording, format_report


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print a JSON object")
    parser.add_argument("--steps", type=int, default=20000, help="steps per measurement")
    parser.add_argument("--no-recording", action="store_true", help="skip the recording timing")
    args = parser.parse_args(argv)
    r = bench(args.steps)
    if not args.no_recording:
        r.update(bench_recording())
    if args.json:
        json.dump(r, sys.stdout, indent=2)
        sys.stdout.write("\n")
    else:
        print(format_report(r))
    return 0


if __name__ == "__main__":
    sys.exit(main())
