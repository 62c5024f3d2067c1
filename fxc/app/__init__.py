"""The application layer: what users run.

Takes: command lines and files.  Gives: `cli` (the `fxc` command), `compile` (outputs and
manifest.json), `cache` (the compile cache), `gallery`, `info` (the `fxc info` text), `report`
(`fxc report`: error against run time), `outputs` (every output file: temporary file and
rename, `OutputError`), `progress` (the progress line of batch work on a terminal).
The only layer that may import every other.
"""
