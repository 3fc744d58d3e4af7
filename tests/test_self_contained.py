"""The repository stands alone: no tracked file points outside it (to notes that are not part
of it) or to issue numbers of a tracker; the facts such references stood for live in docs/.
"""

import pathlib
import re
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parent.parent

# Each pattern is assembled from parts so that this file does not match itself.
_DOT = r"\."
FORBIDDEN = {
    "a path outside the repository": re.compile(_DOT * 2 + "/" + "shared"),
    "the physics notes outside the repository": re.compile("physics" + "_spec" + _DOT + "md"),
    "the MuJoCo notes outside the repository": re.compile("MUJOCO" + "_NOTES" + "(" + _DOT + "md)?"),
    "the design card outside the repository": re.compile(r"\b" + "DES" + "IGN" + r"(" + _DOT + r"md|:)"),
    "the style guide outside the repository": re.compile("STY" + "LE" + _DOT + "md"),
    "an issue number": re.compile(r"(?i)\b" + "iss" + r"ue\s*#?\s*\d+"),
    # the outside notes cited by their section numbers; the same sections are now
    # docs/equations.md's
    "a section of the outside physics notes": re.compile(r"(?i)\b" + "sp" + r"ec(\s+sections?)?\s+\d"),
}


def _tracked_text_files() -> list[pathlib.Path]:
    try:
        out = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                             cwd=REPO, capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout")
    files = []
    for name in out.decode().split("\0"):
        path = REPO / name
        if name and path.is_file():
            try:
                path.read_text(encoding="utf-8")
            except UnicodeDecodeError:
                continue   # binary
            files.append(path)
    return files


def test_patterns_catch_what_they_must():
    """The patterns would catch each kind of reference (else the scan below proves nothing)."""
    samples = {"a path outside the repository": "see ../" + "shared/x",
               "the physics notes outside the repository": "physics" + "_spec.md section 2",
               "the MuJoCo notes outside the repository": "[P MUJOCO" + "_NOTES]",
               "the design card outside the repository": "(DES" + "IGN.md keys)",
               "the style guide outside the repository": "STY" + "LE.md",
               "an issue number": "(Iss" + "ue 12)",
               "a section of the outside physics notes": "(sp" + "ec section 11)"}
    for what, text in samples.items():
        assert FORBIDDEN[what].search(text), what
    assert not FORBIDDEN["an issue number"].search("no issues here; tissue 3")


def test_no_file_refers_outside_the_repository_or_to_issue_numbers():
    hits = []
    for path in _tracked_text_files():
        for lineno, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            for what, pattern in FORBIDDEN.items():
                if pattern.search(line):
                    hits.append(f"{path.relative_to(REPO)}:{lineno}: {what}: {line.strip()[:80]}")
    assert not hits, f"{len(hits)} references (copy the facts into docs/ instead):\n" + "\n".join(hits)
