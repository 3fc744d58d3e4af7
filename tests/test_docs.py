"""The documentation against the code and against itself.

README's performance figures are the generated docs/benchmarks.md's, verbatim; every
relative link in README.md and docs/*.md resolves (file and heading); the reference pages
list every module, terrain, config key and command that exists.
"""

import dataclasses
import pathlib
import re

import pytest

from caterpillar_mj import bench, cli, config, terrain

ROOT = pathlib.Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
DOCS = sorted((ROOT / "docs").glob("*.md"))
PAGES = [README, *DOCS]
BENCHMARKS = ROOT / "docs" / "benchmarks.md"


def text(path: pathlib.Path) -> str:
    return path.read_text(encoding="utf-8")


def without_code_blocks(md: str) -> str:
    return re.sub(r"^```.*?^```", "", md, flags=re.S | re.M)


def section(md: str, title: str) -> str:
    """The body of the ``## title`` section (up to the next heading of that level or above)."""
    m = re.search(rf"^(#+) {re.escape(title)}\s*$", md, flags=re.M)
    assert m, f"no section {title!r}"
    level = len(m.group(1))
    rest = md[m.end():]
    end = re.search(rf"^#{{1,{level}}} ", rest, flags=re.M)
    return rest[:end.start()] if end else rest


# --- README's figures are the generated file's ---------------------------------------------

def test_readme_performance_block_is_the_generated_files():
    assert BENCHMARKS.exists(), "docs/benchmarks.md is missing: run `make bench`"
    why = bench.readme_mismatch(text(README), text(BENCHMARKS))
    assert why is None, f"{why}: run `make bench-readme` (or `make bench`)"


def test_the_check_fails_on_a_modified_copy():
    readme, generated = text(README), text(BENCHMARKS)
    block = bench.extract_block(readme)
    assert block is not None
    # one figure changed: the first digit of the block's table
    m = re.search(r"\|[^|\n]*?(\d)", block[block.index("| measure"):])
    assert m, "the block holds no figure"
    start = block.index("| measure") + m.start(1)
    changed = block[:start] + str((int(block[start]) + 1) % 10) + block[start + 1:]
    why = bench.readme_mismatch(readme.replace(block, changed), generated)
    assert why is not None and "differs" in why
    # a line dropped, the markers gone, or no block in the generated file
    shorter = "\n".join(line for k, line in enumerate(block.splitlines()) if k != 1)
    assert bench.readme_mismatch(readme.replace(block, shorter), generated) is not None
    assert bench.readme_mismatch(readme.replace(block, "figures"), generated) is not None
    assert bench.readme_mismatch(readme, generated.replace(bench.BLOCK_BEGIN, "")) is not None


#: Figures of a benchmark run, which belong in docs/benchmarks.md (and history.md) only.
FIGURE = re.compile(r"\d[\d.]*\s?x real time|\d+\s?us per world-step|\d[\d.]*x aggregate"
                    r"|\d+\s?MiB|x serial bare|\d\s?steps/s")


def test_no_other_reference_page_quotes_benchmark_figures():
    readme = text(README)
    block = bench.extract_block(readme) or ""
    performance = section(readme.replace(block, ""), "Performance")
    assert not re.search(r"\d", performance), (
        "README's Performance section quotes figures outside the generated block")
    pages = {README: readme.replace(block, "")}
    pages.update({p: text(p) for p in DOCS if p.name not in ("benchmarks.md", "history.md")})
    for path, md in pages.items():
        m = FIGURE.search(md)
        assert m is None, f"{path.name} quotes a benchmark figure ({m.group(0)!r}): link docs/benchmarks.md"


# --- links ----------------------------------------------------------------------------------

LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")


def slug(heading: str) -> str:
    """GitHub's anchor of a heading."""
    t = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", heading)
    t = t.replace("`", "").replace("*", "").strip().lower()
    return re.sub(r"[^\w\- ]", "", t).replace(" ", "-")


def anchors(md: str) -> set[str]:
    seen: dict[str, int] = {}
    out = set()
    for m in re.finditer(r"^#+ (.+?)\s*$", without_code_blocks(md), flags=re.M):
        s = slug(m.group(1))
        n = seen.get(s, 0)
        out.add(s if n == 0 else f"{s}-{n}")
        seen[s] = n + 1
    return out


def links(path: pathlib.Path):
    for m in LINK.finditer(without_code_blocks(text(path))):
        target = m.group(1)
        if re.match(r"[a-z]+:", target):      # http:, https:, mailto:
            continue
        yield target


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_every_relative_link_resolves(page):
    bad = []
    for target in links(page):
        file, _, fragment = target.partition("#")
        dest = (page.parent / file).resolve() if file else page
        if not dest.exists():
            bad.append(f"{target}: no file {dest.relative_to(ROOT) if ROOT in dest.parents else dest}")
            continue
        if ROOT not in dest.parents:
            bad.append(f"{target}: outside the repository")
        elif fragment and dest.suffix == ".md" and fragment not in anchors(text(dest)):
            bad.append(f"{target}: no heading #{fragment} in {dest.name}")
    assert not bad, f"{page.name}: " + "; ".join(bad)


def test_every_doc_is_in_the_readme_doc_map():
    doc_map = section(text(README), "Documentation")
    for path in DOCS:
        assert f"(docs/{path.name})" in doc_map, f"docs/{path.name} is missing from README's doc map"


# --- the reference pages list what exists ---------------------------------------------------

PACKAGE = ROOT / "caterpillar_mj"
MODULES = sorted(p.relative_to(PACKAGE) for p in PACKAGE.rglob("*.py") if "__pycache__" not in p.parts)


def _layout_entries(block: str, name: pathlib.Path) -> bool:
    """Whether the layout block lists module ``name`` (on its package's lines if nested)."""
    if len(name.parts) == 1:
        return re.search(rf"(?<![\w/]){re.escape(name.name)}\b", block) is not None
    package = name.parts[0]
    m = re.search(rf"^( *){package}/.*$", block, flags=re.M)
    if m is None:
        return False
    lines, indent = [m.group(0)], len(m.group(1))
    for line in block[m.end() + 1:].splitlines():   # the lines indented below the package's
        if len(line) - len(line.lstrip()) <= indent:
            break
        lines.append(line)
    return re.search(rf"(?<![\w/]){re.escape(name.name)}\b", "\n".join(lines)) is not None


def test_readme_layout_lists_every_module():
    layout = section(text(README), "Layout")
    missing = [str(m) for m in MODULES if not _layout_entries(layout, m)]
    assert not missing, f"README's layout lacks {missing}"
    for name in ("caterpillar.yaml", "manduca.yaml"):
        assert name in layout


def test_architecture_covers_every_module():
    modules = section(text(ROOT / "docs" / "architecture.md"), "Modules")
    missing = [str(m) for m in MODULES if not _layout_entries(modules, m)]
    assert not missing, f"docs/architecture.md's module list lacks {missing}"


def test_interface_lists_every_terrain_with_its_parameters():
    table = section(text(ROOT / "docs" / "interface.md"), "Terrains")
    for name, make in terrain.TERRAINS.items():
        row = re.search(rf"^\| `{name}` \|.*$", table, flags=re.M)
        assert row, f"docs/interface.md has no row for terrain {name}"
        for param in make().params:
            assert f"`{param}`" in row.group(0), f"terrain {name}: parameter {param} undocumented"


def _config_keys(obj, prefix=""):
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if dataclasses.is_dataclass(value):
            yield from _config_keys(value, f"{prefix}{f.name}.")
        elif value is not None:   # (a section the gait has none of)
            yield f"{prefix}{f.name}"


def test_interface_lists_every_config_key_and_no_other():
    table = section(text(ROOT / "docs" / "interface.md"), "Config keys")
    keys = {key for gait in ("caterpillar", "manduca")   # the thesis and the wave gait
            for key in _config_keys(config.load_config(gait))}
    listed = set(re.findall(r"^\| `([\w.]+)` \|", table, flags=re.M))
    assert not keys - listed, f"undocumented config keys: {sorted(keys - listed)}"
    assert not listed - keys, f"docs/interface.md lists keys that do not exist: {sorted(listed - keys)}"


def test_readme_lists_every_command():
    commands = section(text(README), "Command line")
    sub = next(a for a in cli.build_parser()._actions if a.dest == "command")
    for name in sub.choices:
        assert f"`caterpillar-mj {name}" in commands, f"README's command table lacks {name}"
