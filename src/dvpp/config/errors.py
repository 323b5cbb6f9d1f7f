"""One-line error messages for configuration problems.

Every problem is reported as ONE line::

    <file>: <key.path[2].sub>: <message; what is allowed>

e.g. ``boats/x.yaml: hulls[1].lwl: expected a length (e.g. '12 m'), got '12 kn'``.
:func:`format_validation_error` translates pydantic errors (missing,
extra_forbidden, literal_error, range, type and dvpp unit errors) into such
lines; it walks the model's annotations to name the allowed keys / values and
to drop pydantic's discriminator tags from key paths.  No tracebacks, no
pydantic URLs.
"""

from __future__ import annotations

import types
import typing
from typing import Any, Iterable, Literal, Union, get_args, get_origin

from pydantic import AliasChoices, BaseModel, ValidationError

from .units import describe_input


class ConfigError(Exception):
    """Invalid configuration; ``lines`` holds every one-line error message."""

    def __init__(self, lines: Iterable[str]):
        self.lines: list[str] = list(lines)
        super().__init__("\n".join(self.lines))


def format_path(parts: Iterable[str | int]) -> str:
    """``("hulls", 1, "lwl")`` -> ``"hulls[1].lwl"``."""
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def _printable(text: str) -> str:
    """``text`` with control and other non-printable characters escaped (``\\x1e``), so that
    a key or value from a file can never break the one-line format."""
    return "".join(ch if ch.isprintable() else ch.encode("unicode_escape").decode("ascii")
                   for ch in text)


def format_line(file: str, path: str, message: str) -> str:
    """``<file>: <path>: <message>`` (path omitted when empty), on one line."""
    message = _printable(" ".join(str(message).split()))
    path = _printable(str(path))
    return f"{file}: {path}: {message}" if path else f"{file}: {message}"


# --------------------------------------------------------------------------- annotation walking

def _unwrap(tp: Any) -> Any:
    """Strip Annotated[...] and Optional[...] (a single non-None member)."""
    while True:
        if get_origin(tp) is typing.Annotated:
            tp = get_args(tp)[0]
            continue
        if get_origin(tp) in (Union, types.UnionType):
            members = [a for a in get_args(tp) if a is not type(None)]
            if len(members) == 1:
                tp = members[0]
                continue
        return tp


def _is_model(tp: Any) -> bool:
    return isinstance(tp, type) and issubclass(tp, BaseModel)


def _field(model: type[BaseModel], key: str) -> Any:
    for name, info in model.model_fields.items():
        alias = info.validation_alias
        names = {name, info.alias}
        if isinstance(alias, AliasChoices):
            names.update(c for c in alias.choices if isinstance(c, str))
        elif isinstance(alias, str):
            names.add(alias)
        if key in names:
            return info.annotation
    return None


def _union_members(tp: Any) -> list[Any]:
    if get_origin(tp) in (Union, types.UnionType):
        return [_unwrap(a) for a in get_args(tp) if a is not type(None)]
    return []


def _tag_member(tp: Any, key: Any) -> Any:
    """If ``tp`` is a discriminated union and ``key`` one of its tags, the member."""
    for m in _union_members(tp):
        for tag in ("type", "law"):  # the discriminators: perturbations, control laws
            if _is_model(m) and tag in m.model_fields:
                ann = _unwrap(m.model_fields[tag].annotation)
                if get_origin(ann) is Literal and key in get_args(ann):
                    return m
    return None


def _step(tp: Any, key: Any) -> Any:
    tp = _unwrap(tp)
    if _is_model(tp):
        return _field(tp, key) if isinstance(key, str) else None
    origin, args = get_origin(tp), get_args(tp)
    if origin is list and isinstance(key, int):
        return args[0] if args else None
    if origin is tuple and isinstance(key, int):
        if len(args) == 2 and args[1] is Ellipsis:
            return args[0]
        return args[key] if key < len(args) else None
    if origin is dict:
        return args[1] if args else None
    return None


def resolve_loc(root: type[BaseModel], loc: tuple) -> tuple[str, Any, Any]:
    """Walk ``loc`` from model ``root``: (printable path, annotation at loc, parent annotation)."""
    parts: list[str | int] = []
    tp: Any = root
    parent: Any = None
    for key in loc:
        if key == "[key]":  # pydantic marks errors in a mapping's key this way
            continue
        member = _tag_member(_unwrap(tp), key) if tp is not None else None
        if member is not None:  # pydantic's discriminator tag: not a user key
            tp = member
            continue
        parts.append(key)
        parent, tp = tp, (_step(tp, key) if tp is not None else None)
    return format_path(parts), tp, parent


# --------------------------------------------------------------------------- messages

def _choices(values: Iterable[Any]) -> str:
    return ", ".join(repr(v) for v in values)


def _allowed_keys(parent: Any) -> str:
    model = _unwrap(parent)
    if not _is_model(model):
        return ""
    if getattr(model, "allowed_keys_hint", None):
        return model.allowed_keys_hint
    return ", ".join(model.model_fields)


def _literal_values(tp: Any) -> tuple | None:
    tp = _unwrap(tp)
    if get_origin(tp) is Literal:
        return get_args(tp)
    return None


def _message(err: dict, tp: Any, parent: Any) -> str:
    kind = err["type"]
    ctx = err.get("ctx") or {}
    given = describe_input(err.get("input"))
    if kind.startswith("dvpp_"):
        return err["msg"]
    if kind == "missing":
        return "missing (required)"
    if kind == "extra_forbidden":
        allowed = _allowed_keys(parent)
        return f"unknown key (allowed: {allowed})" if allowed else "unknown key"
    if kind in ("literal_error", "enum"):
        values = _literal_values(tp)
        expected = _choices(values) if values else str(ctx.get("expected", ""))
        return f"must be one of {expected}, got {given}"
    if kind == "union_tag_invalid":
        return f"must be one of {ctx.get('expected_tags')}, got {ctx.get('tag')!r}"
    if kind == "union_tag_not_found":
        members = _union_members(_unwrap(tp))
        tags = [get_args(_unwrap(m.model_fields["type"].annotation))[0] for m in members if _is_model(m)]
        return f"missing (required; one of {_choices(tags)})"
    if kind in ("greater_than", "greater_than_equal", "less_than", "less_than_equal"):
        op = {"greater_than": ">", "greater_than_equal": ">=", "less_than": "<", "less_than_equal": "<="}[kind]
        bound = next(iter(ctx.values()), "")
        return f"{given} is out of range (allowed {op} {bound})"
    if kind in ("float_type", "float_parsing", "int_type", "int_parsing", "finite_number"):
        if isinstance(err.get("input"), str):
            return f"expected a plain number (no unit), got {given}"
        return f"expected a number, got {given}"
    if kind in ("int_from_float", "int_parsing_size"):
        return f"expected a whole number, got {given}"
    if kind in ("string_type", "string_unicode"):
        return f"expected a text string, got {given}"
    if kind in ("bool_type", "bool_parsing"):
        return f"expected true or false, got {given}"
    if kind in ("list_type", "tuple_type", "set_type"):
        return f"expected a list, got {given}"
    if kind in ("dict_type", "model_type", "model_attributes_type", "mapping_type"):
        keys = _allowed_keys(tp)
        return f"expected a mapping (key: value{'; keys: ' + keys if keys else ''}), got {given}"
    if kind in ("too_short", "too_long"):
        n = ctx.get("min_length" if kind == "too_short" else "max_length")
        bound = "at least" if kind == "too_short" else "at most"
        return f"expected {bound} {n} {'entry' if n == 1 else 'entries'}, got {ctx.get('actual_length')}"
    if kind == "value_error":
        return str(ctx.get("error", err["msg"]))
    return f"{err['msg']} (got {given})"


def format_validation_error(error: ValidationError, model: type[BaseModel], file: str) -> list[str]:
    """All errors of ``error`` (raised validating ``model``) as one-line messages."""
    lines = []
    for err in error.errors(include_url=False):
        loc = tuple(err["loc"])
        path, tp, parent = resolve_loc(model, loc)
        if err["type"] in ("union_tag_not_found", "union_tag_invalid"):
            path = f"{path}.type" if path else "type"
        lines.append(format_line(file, path, _message(err, tp, parent)))
    return lines
