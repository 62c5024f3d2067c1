"""The benchmark runner: `python tools/bench/run.py` regenerates tools/bench/RESULTS.md."""
