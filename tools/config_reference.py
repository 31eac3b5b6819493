"""The configuration reference, generated from the config schema (`ars_dist.config`): every key with its type,
default, bounds and description (each field's docstring), one table per section.

`python -m tools.config_reference docs/configuration.md [--write]` prints the reference as the schema says it
should be, or rewrites it in place between `<!-- config-reference -->` and `<!-- /config-reference -->`."""

from __future__ import annotations

import json
import re
import sys
import types
import typing
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import annotated_types
from pydantic import BaseModel
from pydantic.fields import FieldInfo
from pydantic_core import PydanticUndefined

from ars_dist.config import Config

BLOCK = re.compile(r"(<!-- config-reference -->\n)(.*?)(<!-- /config-reference -->)", re.S)
BOUNDS = ((annotated_types.Ge, "≥", "ge"), (annotated_types.Gt, ">", "gt"), (annotated_types.Le, "≤", "le"),
          (annotated_types.Lt, "<", "lt"), (annotated_types.MinLen, "length ≥", "min_length"),
          (annotated_types.MaxLen, "length ≤", "max_length"))


def _sections(model: type[BaseModel]) -> list[type[BaseModel]]:
    """The models a field may hold (a section, or a section among a union's members)."""
    out = []
    for field in model.model_fields.values():
        for t in (field.annotation, *typing.get_args(field.annotation)):
            for inner in (t, *typing.get_args(t)):
                if isinstance(inner, type) and issubclass(inner, BaseModel) and inner not in out:
                    out.append(inner)
    return out


def fields(model: type[BaseModel] = Config, prefix: str = "") -> Iterator[tuple[str, FieldInfo, type[BaseModel]]]:
    """(dotted key, field, the model it is in) for every key of the schema, depth first."""
    for name, field in model.model_fields.items():
        yield prefix + name, field, model
        nested = [m for m in _sections(model) if _holds(field, m)]
        for section in nested:
            item = "[]" if typing.get_origin(field.annotation) is list else ""
            yield from fields(section, f"{prefix}{name}{item}.")


def _holds(field: FieldInfo, section: type[BaseModel]) -> bool:
    stack: list[Any] = [field.annotation]
    while stack:
        t = stack.pop()
        if t is section:
            return True
        stack.extend(typing.get_args(t))
    return False


def _type(annotation: Any) -> str:
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return "section"
    if typing.get_origin(annotation) is typing.Literal:
        return " \\| ".join(json.dumps(a) for a in typing.get_args(annotation))
    if typing.get_origin(annotation) in (typing.Union, types.UnionType):
        return " \\| ".join(_type(a) for a in typing.get_args(annotation))
    text = getattr(annotation, "__name__", None) if typing.get_origin(annotation) is None else None
    return "null" if annotation is type(None) else text or str(annotation).replace("typing.", "")


def _default(field: FieldInfo) -> str:
    if field.default_factory is not None:
        value = field.default_factory()  # type: ignore[call-arg]
    elif field.default is PydanticUndefined:
        return "required"
    else:
        value = field.default
    if isinstance(value, BaseModel):
        return "(section)"
    return f"`{json.dumps(value if not isinstance(value, tuple) else list(value))}`"


def _number(value: float) -> str:
    return str(value) if isinstance(value, int) else f"{value:g}" if abs(value) < 1e5 else f"{value:.0f}"


def _bounds(field: FieldInfo) -> str:
    out = []
    for meta in field.metadata:
        for kind, symbol, attr in BOUNDS:
            if isinstance(meta, kind):
                out.append(f"{symbol} {_number(getattr(meta, attr))}")
    return ", ".join(out)


def missing_descriptions() -> list[str]:
    return [key for key, field, _model in fields() if not (field.description or "").strip()]


def render() -> str:
    lines: list[str] = []
    current = None
    for key, field, _model in fields():
        section = key.rsplit(".", 1)[0] if "." in key else "(top level)"
        if section != current:
            lines += ["", f"### `{section}`" if section != "(top level)" else "### Top level", "",
                      "| key | type | default | bounds | meaning |", "|---|---|---|---|---|"]
            current = section
        description = " ".join((field.description or "").split()).replace("|", "\\|").replace("<", "&lt;")
        lines.append(f"| `{key}` | {_type(field.annotation)} | {_default(field)} | {_bounds(field)} | "
                     f"{description} |")
    return "\n".join(lines).strip() + "\n"


def main(argv: list[str] | None = None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    if not args or args[0].startswith("-"):
        print("usage: python -m tools.config_reference docs/configuration.md [--write]", file=sys.stderr)
        return 2
    path = Path(args[0])
    text = path.read_text()
    if not BLOCK.search(text):
        print(f"error: {path} has no <!-- config-reference --> block", file=sys.stderr)
        return 2
    new = BLOCK.sub(lambda m: m.group(1) + render() + m.group(3), text)
    if "--write" in args:
        path.write_text(new)
    else:
        print(render())
    return 0


if __name__ == "__main__":
    sys.exit(main())
