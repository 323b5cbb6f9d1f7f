"""Loading boat and scenario YAML files, collecting every error at once.

Public functions:

* :func:`load_boat` ``(path) -> BoatConfig`` and :func:`load_scenario`
  ``(path) -> ScenarioConfig`` raise :class:`ConfigError` carrying *all*
  error lines; warnings are kept on the object (``.warnings`` for boats).
* :func:`check_files` ``(boat_path, scenario_path=None) -> list[str]``: all
  error lines (empty when fine), including scenario-vs-boat checks.
* :func:`collect_issues` ``(boat_path, scenario_path=None) ->
  (errors, warnings)``: the same errors plus the physics-sanity warnings.
* :func:`run_check` ``(boat_path, scenario_path=None) -> int``: prints errors
  and ``warning: ...`` lines to stderr, ``OK: <file> is valid`` to stdout on
  success; returns 0, or 2 on any error.  ``dvpp check`` calls it.

Order of checks per file: YAML syntax (``file:line``), schema (pydantic, all
errors), then consistency checks (:mod:`dvpp.config.checks`).  When the
schema fails, the element checks still run on the sections that validate on
their own (e.g. a bad offsets CSV is reported together with a bad unit
elsewhere); cross-element checks need the whole file to validate.
Relative CSV paths are resolved against the YAML file's folder.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any, Callable

import yaml
from pydantic import BaseModel, TypeAdapter, ValidationError

from dvpp import limits

from . import checks
from .errors import ConfigError, format_line, format_validation_error
from .schema import BoatConfig, ScenarioConfig

PathLike = str | Path


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that rejects duplicate mapping keys, nesting deeper than
    :data:`~dvpp.limits.MAX_YAML_DEPTH` (before the recursion that a file of 10 000
    ``[`` would overflow) and integers longer than :data:`~dvpp.limits.MAX_INT_DIGITS`
    (kept as an :class:`OversizedNumber`, which every schema refuses with its key path)."""

    _depth = 0

    def compose_node(self, parent, index):
        self._depth += 1
        try:
            if self._depth > limits.MAX_YAML_DEPTH:
                raise yaml.composer.ComposerError(
                    None, None, f"lists and mappings nested deeper than {limits.MAX_YAML_DEPTH} "
                    f"levels (allowed at most {limits.MAX_YAML_DEPTH})",
                    self.peek_event().start_mark)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


class OversizedNumber:
    """An integer of a YAML file with more than MAX_INT_DIGITS digits (never converted)."""

    def __init__(self, digits: int):
        self.digits = digits

    def __repr__(self) -> str:
        return f"an integer of {self.digits} digits (allowed at most {limits.MAX_INT_DIGITS})"


def _construct_int(loader: _UniqueKeyLoader, node: yaml.ScalarNode) -> Any:
    digits = sum(ch.isdigit() for ch in str(node.value))
    if digits > limits.MAX_INT_DIGITS:
        return OversizedNumber(digits)
    return yaml.constructor.SafeConstructor.construct_yaml_int(loader, node)


def _construct_mapping(loader: _UniqueKeyLoader, node: yaml.MappingNode, deep: bool = False) -> dict:
    seen: dict[Any, int] = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if key in seen:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {key!r} (first given on line {seen[key] + 1})", key_node.start_mark)
        seen[key] = key_node.start_mark.line
    return loader.construct_mapping(node, deep=deep)


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_UniqueKeyLoader.add_constructor("tag:yaml.org,2002:int", _construct_int)


def expanded_size(data: Any, limit: int) -> int:
    """Number of values in ``data`` with every shared (aliased) part counted each time it is
    used; stops counting beyond ``limit``. Each distinct container is walked once."""
    memo: dict[int, int] = {}

    def size(obj: Any) -> int:
        if not isinstance(obj, (dict, list)):
            return 1
        key = id(obj)
        if key not in memo:
            memo[key] = limit + 1  # a cycle (a recursive alias) counts as too large
            items = obj.values() if isinstance(obj, dict) else obj
            total = 1 + (len(obj) if isinstance(obj, dict) else 0)
            for item in items:
                total += size(item)
                if total > limit:
                    break
            memo[key] = total
        return memo[key]

    return size(data)


def read_error_reason(err: Exception) -> str:
    """``permission denied``, ``not UTF-8 text``, ... for a file that cannot be read."""
    if isinstance(err, PermissionError):
        return "permission denied"
    if isinstance(err, UnicodeDecodeError):
        return "not UTF-8 text"
    if isinstance(err, OSError) and err.strerror:
        return err.strerror[0].lower() + err.strerror[1:]
    return type(err).__name__


def read_yaml(path: Path, label: str) -> tuple[dict | None, list[str]]:
    """Parse ``path``; errors as one-line messages (``file:line: ...``).

    A file name too long for the file system, a file larger than MAX_YAML_BYTES, nesting deeper
    than MAX_YAML_DEPTH or more than MAX_YAML_NODES values (aliases expanded) is refused
    (dvpp.limits)."""
    problem = limits.path_name_problem(path)
    if problem:
        return None, [format_line(label[:80], "", problem)]
    try:
        if not path.is_file():
            return None, [format_line(label, "", "file not found" if not path.exists()
                                      else "is not a file")]
        size = path.stat().st_size
        if size > limits.MAX_YAML_BYTES:
            return None, [format_line(label, "", f"the file is {size} bytes (allowed at most "
                                                 f"{limits.MAX_YAML_BYTES} for a YAML file)")]
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        return None, [format_line(label, "", f"cannot be read ({read_error_reason(err)})")]
    try:
        data = yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 (SafeLoader subclass)
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        where = f"{label}:{mark.line + 1}" if mark else label
        text = str(err.problem or err.context or "invalid YAML")
        if mark:
            text += f" (column {mark.column + 1})"
        if err.context and err.context_mark and err.problem and err.context_mark is not mark:
            text += f", {err.context} started on line {err.context_mark.line + 1}"
        return None, [f"{where}: YAML syntax error: {' '.join(text.split())}"]
    except yaml.YAMLError as err:
        return None, [f"{label}: YAML syntax error: {' '.join(str(err).split())}"]
    except (RecursionError, ValueError, OverflowError) as err:  # a value PyYAML cannot build
        return None, [f"{label}: YAML value error: {' '.join(str(err).split())[:200]}"]
    if expanded_size(data, limits.MAX_YAML_NODES) > limits.MAX_YAML_NODES:
        return None, [format_line(label, "", f"more than {limits.MAX_YAML_NODES} values once "
                                             f"its aliases (*name) are expanded (allowed at "
                                             f"most {limits.MAX_YAML_NODES})")]
    if data is None:
        return None, [format_line(label, "", "the file is empty (expected a mapping of keys)")]
    if not isinstance(data, dict):
        return None, [format_line(label, "", f"expected a mapping of keys at the top level, "
                                             f"got {type(data).__name__}")]
    return data, []


def _partial_checks(data: dict, sections: dict, context: dict, rep: checks.Report) -> None:
    """Run element checks on the sections of ``data`` that validate by themselves."""
    for key, (model, check, is_list) in sections.items():
        raw = data.get(key)
        items = list(enumerate(raw)) if is_list and isinstance(raw, list) else (
            [(None, raw)] if not is_list and isinstance(raw, dict) else [])
        adapter = TypeAdapter(model)
        for i, item in items:
            try:
                element = adapter.validate_python(item, context=context)
            except ValidationError:
                continue
            check(element, rep, key if i is None else f"{key}[{i}]")


def _load(path: PathLike, model: type[BaseModel], check_all: Callable, sections: dict,
          raw_check: Callable | None = None) -> tuple[Any, list[str], list[str]]:
    label = str(path)
    path = Path(path)
    data, errors = read_yaml(path, label)
    if data is None:
        return None, errors, []
    context = {"base_dir": path.parent}
    rep = checks.Report()
    try:
        obj = model.model_validate(data, context=context)
    except ValidationError as err:
        errors = format_validation_error(err, model, label)
        _partial_checks(data, sections, context, rep)
        if raw_check is not None:
            raw_check(data, rep)
        return None, errors + rep.error_lines(label), rep.warning_lines(label)
    obj._source = label
    check_all(obj, rep)
    return obj, rep.error_lines(label), rep.warning_lines(label)


def _boat(path: PathLike) -> tuple[BoatConfig | None, list[str], list[str]]:
    boat, errors, warnings = _load(path, BoatConfig, checks.check_boat, checks.BOAT_SECTIONS, checks.check_boat_raw)
    if boat is not None:
        boat._warnings = list(warnings)
    return boat, errors, warnings


def _scenario(path: PathLike) -> tuple[ScenarioConfig | None, list[str], list[str]]:
    return _load(path, ScenarioConfig, checks.check_scenario, checks.SCENARIO_SECTIONS)


def load_boat(path: PathLike) -> BoatConfig:
    """Load and fully check a boat YAML file; raises :class:`ConfigError`.

    The returned boat has its CSV tables attached (``hull.stations``,
    ``sail.coefficient_table``) and its warnings in ``boat.warnings``.
    """
    boat, errors, _ = _boat(path)
    if errors:
        raise ConfigError(errors)
    return boat


def load_scenario(path: PathLike) -> ScenarioConfig:
    """Load and check a scenario YAML file (checks that need no boat); raises :class:`ConfigError`."""
    scenario, errors, _ = _scenario(path)
    if errors:
        raise ConfigError(errors)
    return scenario


def collect_issues(boat_path: PathLike, scenario_path: PathLike | None = None
                   ) -> tuple[list[str], list[str]]:
    """``(errors, warnings)`` for a boat file and optionally a scenario file."""
    boat, errors, warnings = _boat(boat_path)
    if scenario_path is not None:
        scenario, s_errors, s_warnings = _scenario(scenario_path)
        errors += s_errors
        warnings += s_warnings
        if boat is not None and scenario is not None:
            errors += checks.check_scenario_against_boat(boat, scenario)
    return errors, warnings


def check_files(boat_path: PathLike, scenario_path: PathLike | None = None) -> list[str]:
    """All error lines for the files (empty list if they are valid).

    Warnings are not included; use :func:`collect_issues` to get them too.
    """
    return collect_issues(boat_path, scenario_path)[0]


def run_check(boat_path: PathLike, scenario_path: PathLike | None = None) -> int:
    """Check the files, print the result, return the exit code (0 ok, 2 errors).

    Error lines and ``warning: <line>`` go to stderr; on success
    ``OK: <file> is valid`` (one line per file) goes to stdout.
    """
    try:
        errors, warnings = collect_issues(boat_path, scenario_path)
    except Exception as err:  # a bug in dvpp must not print a traceback to the user
        print(f"{boat_path}: internal error while checking: {type(err).__name__}: {err}", file=sys.stderr)
        return 2
    for line in errors:
        print(line, file=sys.stderr)
    for line in warnings:
        print(f"warning: {line}", file=sys.stderr)
    if errors:
        return 2
    for file in (boat_path, scenario_path):
        if file is not None:
            print(f"OK: {file} is valid")
    return 0
