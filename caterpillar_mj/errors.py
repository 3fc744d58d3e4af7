"""The package's input errors: each names the offending field (a dotted key or argument)."""

from __future__ import annotations


class FieldError(ValueError):
    """A value given by the user is not valid; ``field`` names it (``""`` if none applies). The
    message reads ``field: what is wrong and the allowed range``."""

    def __init__(self, field: str, message: str):
        self.field = field
        super().__init__(f"{field}: {message}" if field else message)
