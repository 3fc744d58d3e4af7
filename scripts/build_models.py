#!/usr/bin/env python
"""Regenerate the checkout's models/ (the MJCF and a copy of the defaults) from
caterpillar_mj/configs/caterpillar.yaml: `caterpillar-mj generate --out <checkout>/models`
(another --out wins)."""
import pathlib
import sys

from caterpillar_mj.cli import main

MODELS = pathlib.Path(__file__).resolve().parent.parent / "models"

if __name__ == "__main__":
    args = sys.argv[1:]
    if "--out" not in args:
        args += ["--out", str(MODELS)]
    sys.exit(main(["generate", *args]))
