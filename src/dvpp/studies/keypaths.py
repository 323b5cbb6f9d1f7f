"""Key paths of boat and scenario files: parse, look up and set them in the raw YAML mappings.

``appendages[foil_port].tip.angle`` reads as: key ``appendages``, the list item whose ``name`` is
``foil_port``, key ``tip``, key ``angle``; ``mass.cg[0]`` indexes a list by position. A path
prefixed ``scenario.`` addresses the scenario file, any other (optionally ``boat.``) the boat
file. :func:`schema_has` checks a path that the file does not give against the pydantic schema
(a key with a default value can be set by a study).
"""

import re
from typing import Union, get_args, get_origin

from dvpp.config.base import StrictModel

SCENARIO_PREFIX = "scenario."
_TOKEN = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)|\[([^\]]+)\]|(\.)")


def parse_path(text):
    """``'appendages[foil_port].tip.angle'`` -> [('key', 'appendages'), ('item', 'foil_port'),
    ('key', 'tip'), ('key', 'angle')]; an integer in brackets is ('index', n)."""
    tokens, pos, expect_key = [], 0, True
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None:
            raise ValueError(f"cannot read {text!r} at character {pos + 1}")
        key, item, dot = m.groups()
        if key is not None:
            if not expect_key:
                raise ValueError(f"expected '.' or '[' before {key!r} in {text!r}")
            tokens.append(("key", key))
            expect_key = False
        elif item is not None:
            if not tokens:
                raise ValueError(f"{text!r} must start with a key")
            item = item.strip()
            tokens.append(("index", int(item)) if re.fullmatch(r"-?\d+", item) else ("item", item))
        else:
            if expect_key:
                raise ValueError(f"unexpected '.' in {text!r}")
            expect_key = True
        pos = m.end()
    if not tokens or expect_key:
        raise ValueError(f"{text!r} is not a key path (e.g. appendages[foil_port].cant)")
    return tokens


def _step_raw(node, tok):
    kind, key = tok
    if kind == "key":
        if not isinstance(node, dict):
            raise KeyError(f"{key!r}: the parent is not a mapping")
        if key not in node:
            raise KeyError(key)
        return node[key]
    if not isinstance(node, list):
        raise KeyError(f"[{key}]: the parent is not a list")
    if kind == "index":
        if not -len(node) <= key < len(node):
            raise KeyError(f"[{key}]: the list has {len(node)} items")
        return node[key]
    names = [x.get("name") for x in node if isinstance(x, dict)]
    for x in node:
        if isinstance(x, dict) and x.get("name") == key:
            return x
    raise KeyError(f"[{key}]: no item of that name (names: {', '.join(map(str, names))})")


def _unwrap_type(tp):
    while True:
        origin = get_origin(tp)
        if origin is Union or (origin is not None and str(origin) == "<class 'types.UnionType'>"):
            members = [a for a in get_args(tp) if a is not type(None)]
            if len(members) != 1:
                return None
            tp = members[0]
        elif origin is not None and getattr(origin, "__name__", "") == "Annotated":
            tp = get_args(tp)[0]
        else:
            return tp


def schema_has(model, tokens):
    """True if the schema of ``model`` has the key path ``tokens`` (list items by name/index)."""
    tp = model
    for kind, key in tokens:
        tp = _unwrap_type(tp)
        if kind == "key":
            if not (isinstance(tp, type) and issubclass(tp, StrictModel)) or key not in tp.model_fields:
                return False
            tp = tp.model_fields[key].annotation
        else:
            if tp is None or get_origin(tp) not in (list, tuple):
                return False
            args = [a for a in get_args(tp) if a is not Ellipsis]
            tp = args[0] if args else None
    return True


def locate(raw, tokens):
    """(parent container, last token, current value or KeyError) of a key path in a mapping."""
    node = raw
    for tok in tokens[:-1]:
        node = _step_raw(node, tok)
    try:
        return node, tokens[-1], _step_raw(node, tokens[-1])
    except KeyError as exc:
        return node, tokens[-1], exc


def set_raw(raw, tokens, value):
    """Set the key path ``tokens`` of the mapping ``raw`` (in place) to ``value``."""
    parent, (kind, key), _ = locate(raw, tokens)
    if kind == "key":
        parent[key] = value
    elif kind == "index":
        parent[key] = value
    else:
        raise KeyError(f"[{key}] selects a list item; give a key after it")


def scaled(base, factor):
    """``base`` (a number or a quantity string '2.0 m', '25 deg in') times ``factor``."""
    if isinstance(base, bool):
        raise ValueError("a yes/no value cannot be scaled")
    if isinstance(base, (int, float)):
        return base * factor
    if isinstance(base, str):
        m = re.match(r"^\s*([+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?)(.*)$", base)
        if m:
            return f"{float(m.group(1)) * factor:.12g}{m.group(4)}"
    raise ValueError(f"cannot scale {base!r}: not a number or a quantity string")


def split_target(path_text):
    if path_text.startswith(SCENARIO_PREFIX):
        return "scenario", path_text[len(SCENARIO_PREFIX):]
    return "boat", path_text[len("boat."):] if path_text.startswith("boat.") else path_text
