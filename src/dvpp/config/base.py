"""Building blocks shared by the boat and scenario schemas.

* :class:`StrictModel` - pydantic base with ``extra="forbid"`` (unknown keys
  are errors),
* :func:`vec3` - a list of exactly 3 quantity strings -> ``tuple[float, float, float]``
  in SI units,
* :data:`Name` - an element / set name (letters, digits, ``_`` and ``-``; no
  dots, because perturbation targets are written ``"<element>.<control>"``),
* :func:`resolve_path` - relative file names resolved against the folder of the
  YAML file (passed as validation context ``{"base_dir": Path}``),
* :data:`DOFS` - the six degrees of freedom in matrix order.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Annotated, Any, ClassVar

import numpy as np
from pydantic import AfterValidator, AliasChoices, BaseModel, BeforeValidator, ConfigDict, Field, model_validator
from pydantic import ValidationInfo, create_model
from pydantic_core import PydanticCustomError

from . import units as u
from dvpp.limits import path_name_problem
from .units import describe_input

#: Degrees of freedom, in the order used for 6x6 matrices (body frame).
DOFS: tuple[str, ...] = ("surge", "sway", "heave", "roll", "pitch", "yaw")
TRANSLATIONS = frozenset(DOFS[:3])


class StrictModel(BaseModel):
    """Base model: unknown keys are errors; values are SI after validation."""

    model_config = ConfigDict(extra="forbid")

    #: Optional text replacing the list of allowed keys in "unknown key" messages.
    allowed_keys_hint: ClassVar[str | None] = None


_NAME_RE = re.compile(r"^[A-Za-z0-9_\-]+$")


def _check_name(value: str) -> str:
    if not _NAME_RE.match(value):
        raise PydanticCustomError(
            "dvpp_name", "{message}",
            {"message": f"must be a name made of letters, digits, '_' or '-' (no spaces or dots), got {value!r}"},
        )
    return value


Name = Annotated[str, AfterValidator(_check_name)]


def vec3(item: Any, example: str) -> Any:
    """Type for ``[x, y, z]``: a list of exactly 3 values of type ``item``.

    ``example`` (e.g. ``"['12 m', '0 m', '1.2 m']"``) is quoted in the message
    when the value is not a list of 3.
    """

    def check(value: Any) -> Any:
        if not isinstance(value, (list, tuple)) or len(value) != 3:
            got = describe_input(value)
            if isinstance(value, (list, tuple)):
                got = f"a list of {len(value)}"
            raise PydanticCustomError(
                "dvpp_vector", "{message}",
                {"message": f"expected a list of 3 values [x, y, z] such as {example}, got {got}"},
            )
        return tuple(value)

    return Annotated[tuple[item, item, item], BeforeValidator(check)]


LengthVec = vec3(u.Length, "['12 m', '0 m', '1.2 m']")
ForceVec = vec3(u.Force, "['0 N', '0 N', '1e4 N']")
MomentVec = vec3(u.Moment, "['0 N m', '0 N m', '0 N m']")


def resolve_path(path: Path, info: ValidationInfo) -> Path:
    """``path`` relative to ``info.context["base_dir"]`` (the YAML folder), if given."""
    base = (info.context or {}).get("base_dir")
    if not path.is_absolute() and base is not None:
        path = Path(base) / path
    return path


def _check_file_name(value: Any) -> Any:
    if not isinstance(value, str) or not value.strip():
        raise PydanticCustomError(
            "dvpp_path", "{message}",
            {"message": f"expected a file name such as 'data/table.csv', got {describe_input(value)}"},
        )
    problem = path_name_problem(value)
    if problem:
        raise PydanticCustomError("dvpp_path", "{message}", {"message": problem})
    return value


FileName = Annotated[Path, BeforeValidator(_check_file_name)]


# --------------------------------------------------------------------------- dof matrices

class DofMatrix(StrictModel):
    """Symmetric 6x6 matrix given by named terms (surge ... yaw and ``a_b`` pairs).

    Unset terms are 0.  :meth:`matrix` returns the ``(6, 6)`` numpy array in
    :data:`DOFS` order.
    """

    allowed_keys_hint: ClassVar[str | None] = (
        "surge, sway, heave, roll, pitch, yaw, or a pair of two different dofs "
        "such as heave_pitch"
    )

    @model_validator(mode="before")
    @classmethod
    def _no_pair_twice(cls, data: Any) -> Any:
        if isinstance(data, dict):
            for i, a in enumerate(DOFS):
                for b in DOFS[i + 1:]:
                    if f"{a}_{b}" in data and f"{b}_{a}" in data:
                        raise PydanticCustomError(
                            "dvpp_rule", "{message}",
                            {"message": f"both {a}_{b} and {b}_{a} given; the matrix is symmetric, give one"},
                        )
        return data

    def matrix(self) -> np.ndarray:
        """The symmetric ``(6, 6)`` matrix in SI units, rows/columns in DOFS order."""
        m = np.zeros((6, 6))
        for i, a in enumerate(DOFS):
            m[i, i] = getattr(self, a)
            for j in range(i + 1, 6):
                m[i, j] = m[j, i] = getattr(self, f"{a}_{DOFS[j]}")
        return m


def dof_matrix_model(name: str, doc: str, tt: u.Kind, rr: u.Kind, tr: u.Kind) -> type[DofMatrix]:
    """Build a :class:`DofMatrix` subclass whose terms have the kinds
    ``tt`` (translation-translation), ``rr`` (rotation-rotation) and ``tr``
    (translation-rotation).  Diagonal terms must be >= 0."""
    fields: dict[str, Any] = {}
    for i, a in enumerate(DOFS):
        kind = tt if a in TRANSLATIONS else rr
        zero = "0 " + kind.examples[0].split(None, 1)[1]
        fields[a] = (u.quantity(kind, ge=zero), 0.0)
        for b in DOFS[i + 1:]:
            ta, tb = a in TRANSLATIONS, b in TRANSLATIONS
            kind = tt if ta and tb else rr if not (ta or tb) else tr
            fields[f"{a}_{b}"] = (
                u.quantity(kind),
                Field(0.0, validation_alias=AliasChoices(f"{a}_{b}", f"{b}_{a}")),
            )
    model = create_model(name, __base__=DofMatrix, __doc__=doc, **fields)
    return model
