#!/usr/bin/env python
"""Regenerate models/*.xml from models/caterpillar.yaml (same as `caterpillar-mj generate`)."""
import sys

from caterpillar_mj.cli import main

if __name__ == "__main__":
    sys.exit(main(["generate", *sys.argv[1:]]))
