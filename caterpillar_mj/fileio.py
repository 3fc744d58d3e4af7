"""File input and output shared by every module: atomic writes, JSON, YAML.

The only place that writes a file through a temporary file and a rename. A writer makes
the temporary file in the destination folder (hidden: ``.NAME.XXXXXXXX.tmp``), flushes it
to disk and renames it onto the destination only once it is complete; on any exception
(or interrupt) the temporary file is removed and the destination is left untouched. The
finished file gets the permissions a plain ``open(path, "w")`` gives (``0o666`` less the
process umask: ``0o644`` with the usual umask ``022``), not the temporary file's ``0o600``.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import pathlib
import secrets
from typing import Any, Callable, Iterator, Mapping

import yaml

from .errors import FieldError

TMP_SUFFIX = ".tmp"
"""How every temporary file's name ends (a stale one can be found by ``.*.tmp``)."""


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_FILE_MODE = 0o666 & ~_umask()   # read once at import: os.umask is process-wide, not thread-safe


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike, suffix: str = TMP_SUFFIX) -> Iterator[pathlib.Path]:
    """A temporary file beside ``path`` to write into; renamed onto ``path`` on success.

    Args:
        path: the destination file.
        suffix: how the temporary file's name ends (e.g. ``".tmp.mp4"`` for a writer that
            picks the format by the extension).

    Yields:
        The temporary file's path (an empty file already exists there).
    """
    path = pathlib.Path(path)
    tmp = _temporary_name(path, suffix)
    try:
        # Created inside the try: an interrupt (SIGTERM as SystemExit, Ctrl-C) that lands
        # right after the file exists still removes it below.
        while True:
            try:
                os.close(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))
                break
            except FileExistsError:
                tmp = _temporary_name(path, suffix)
        yield tmp
        fd = os.open(tmp, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
        os.chmod(tmp, _FILE_MODE)
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def _temporary_name(path: pathlib.Path, suffix: str) -> pathlib.Path:
    """A hidden name beside ``path``: ``.NAME.XXXXXXXX`` + ``suffix`` (random letters)."""
    return path.parent / f".{path.name}.{secrets.token_hex(4)}{suffix}"


def atomic_write(path: str | os.PathLike, content: "str | bytes | Callable[[pathlib.Path], Any]",
                 suffix: str = TMP_SUFFIX) -> pathlib.Path:
    """Write ``path`` atomically; returns it as a :class:`pathlib.Path`.

    Args:
        path: the destination file.
        content: text (written as UTF-8), bytes, or a callable given the temporary file's
            path that writes it (for ``numpy.savez``, ``Figure.savefig``, a video writer).
        suffix: how the temporary file's name ends (see :func:`atomic_path`).
    """
    path = pathlib.Path(path)
    with atomic_path(path, suffix) as tmp:
        if isinstance(content, str):
            tmp.write_text(content, encoding="utf-8")
        elif isinstance(content, (bytes, bytearray, memoryview)):
            tmp.write_bytes(content)
        else:
            content(tmp)
    return path


def json_safe(value: Any) -> Any:
    """``value`` with NaN and infinities as ``None``, numpy scalars and arrays as Python ones."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, Mapping):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    if hasattr(value, "tolist"):   # numpy scalars and arrays
        return json_safe(value.tolist())
    return value


def write_json(path: str | os.PathLike, obj: Any, indent: int | None = 2) -> pathlib.Path:
    """Write ``obj`` as JSON (NaN and infinities as ``null``, a final newline) atomically."""
    text = json.dumps(json_safe(obj), indent=indent, allow_nan=False) + "\n"
    return atomic_write(path, text)


def read_yaml(path: str | os.PathLike, field: str,
              error: type[FieldError] = FieldError) -> dict:
    """Read a YAML file that holds a mapping (an empty file reads as ``{}``).

    Args:
        path: the file.
        field: the field named in the error (e.g. ``"config"``, ``"terrain"``, ``"spec"``).
        error: the :class:`~caterpillar_mj.errors.FieldError` subclass to raise.

    Raises:
        error: the file is missing or unreadable, is not valid YAML (with its line), or
            does not hold a mapping.
    """
    path = pathlib.Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise error(field, f"file not found: {path}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise error(field, f"cannot read {path}: {exc}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1})" if mark is not None else ""
        raise error(field, f"invalid YAML in {path}{where}") from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise error(field, f"{path} must hold a mapping, got {type(data).__name__}")
    return data


__all__ = ["TMP_SUFFIX", "atomic_path", "atomic_write", "json_safe", "read_yaml", "write_json"]
