"""YAML reading with errors that name the file and the line."""

from __future__ import annotations

from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import ValidationError

from .errors import InputError


def read_yaml(path: str | Path) -> Any:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError("file not found", file=path) from None
    except OSError as exc:
        raise InputError(f"cannot read: {exc.strerror}", file=path) from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise InputError(f"malformed YAML{where}: {problem}", file=path) from None


def validation_error(exc: ValidationError, *, file: str | Path | None, prefix: str = "") -> InputError:
    """The first pydantic error as an :class:`InputError` naming its field."""
    first = exc.errors()[0]
    loc = ".".join(str(part) for part in first["loc"])
    field = ".".join(part for part in (prefix, loc) if part)
    message = first["msg"]
    if first["type"] == "extra_forbidden":
        message = "unknown field"
    elif first["type"] == "missing":
        message = "required field is missing"
    return InputError(message, file=file, field=field or None)


Model = TypeVar("Model")


def validated(data: Any, model: type[Model], *, file: str | Path | None, what: str) -> Model:
    """``data`` (what a YAML file held) checked against a pydantic ``model``; errors name the
    file and the first offending field."""
    if not isinstance(data, dict):
        raise InputError(f"{what} must be a mapping", file=file)
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise validation_error(exc, file=file) from None
