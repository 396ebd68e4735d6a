from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Solver")


@_attrs_define
class Solver:
    """Caps of the equilibrium solver.

    Attributes:
        max_iterations (int | None | Unset): Newton iterations at most, 1 to the service's limit (default 60).
        tolerance (float | None | Unset): Largest scaled residual accepted, in (0, 1e-9] (default 1e-9: looser answers
            are not returned).
        continuation_steps (int | None | Unset): Steps of continuation in the control when a direct solve fails, 0–50
            (default 4).
    """

    max_iterations: int | None | Unset = UNSET
    tolerance: float | None | Unset = UNSET
    continuation_steps: int | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        max_iterations: int | None | Unset
        if isinstance(self.max_iterations, Unset):
            max_iterations = UNSET
        else:
            max_iterations = self.max_iterations

        tolerance: float | None | Unset
        if isinstance(self.tolerance, Unset):
            tolerance = UNSET
        else:
            tolerance = self.tolerance

        continuation_steps: int | None | Unset
        if isinstance(self.continuation_steps, Unset):
            continuation_steps = UNSET
        else:
            continuation_steps = self.continuation_steps

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if max_iterations is not UNSET:
            field_dict["max_iterations"] = max_iterations
        if tolerance is not UNSET:
            field_dict["tolerance"] = tolerance
        if continuation_steps is not UNSET:
            field_dict["continuation_steps"] = continuation_steps

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_max_iterations(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        max_iterations = _parse_max_iterations(d.pop("max_iterations", UNSET))

        def _parse_tolerance(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        tolerance = _parse_tolerance(d.pop("tolerance", UNSET))

        def _parse_continuation_steps(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        continuation_steps = _parse_continuation_steps(d.pop("continuation_steps", UNSET))

        solver = cls(
            max_iterations=max_iterations,
            tolerance=tolerance,
            continuation_steps=continuation_steps,
        )

        return solver
