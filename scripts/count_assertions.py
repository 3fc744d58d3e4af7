"""Count the assertions written in a test folder (static: statements in the source).

Counted: ``assert`` statements, ``pytest.raises`` / ``pytest.warns`` blocks and calls, and
calls of any function whose name starts with ``assert`` (``np.testing.assert_array_equal``,
``assert_allclose``, ...). A parametrized test counts once: this is what the code asserts,
not how many times it runs. Compare two versions of the suite with

    python scripts/count_assertions.py tests            # this checkout
    git worktree add /tmp/old <commit> && python scripts/count_assertions.py /tmp/old/tests
"""

from __future__ import annotations

import ast
import pathlib
import sys


def _called_name(node: ast.Call) -> str:
    f = node.func
    return f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(f, ast.Name) else ""


def count(path: pathlib.Path) -> dict[str, int]:
    """Assertions of one test module, by kind."""
    tree = ast.parse(path.read_text(), filename=str(path))
    out = {"assert": 0, "raises/warns": 0, "assert_*()": 0}
    for node in ast.walk(tree):
        if isinstance(node, ast.Assert):
            out["assert"] += 1
        elif isinstance(node, ast.Call):
            name = _called_name(node)
            if name in ("raises", "warns"):
                out["raises/warns"] += 1
            elif name.startswith("assert"):
                out["assert_*()"] += 1
    return out


def main(argv: list[str]) -> int:
    folder = pathlib.Path(argv[1] if len(argv) > 1 else "tests")
    files = sorted(folder.glob("test_*.py"))
    if not files:
        print(f"count_assertions: no test_*.py in {folder}", file=sys.stderr)
        return 2
    total = {"assert": 0, "raises/warns": 0, "assert_*()": 0}
    for path in files:
        c = count(path)
        for k, v in c.items():
            total[k] += v
        print(f"{sum(c.values()):5d}  {path.name}")
    print(f"{sum(total.values()):5d}  total in {len(files)} files "
          + ", ".join(f"{k} {v}" for k, v in total.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
