from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.stop_reason_name import StopReasonName

T = TypeVar("T", bound="SolverReport")


@_attrs_define
class SolverReport:
    """How the solve went.

    Attributes:
        converged (bool): True in every answer.
        iterations (int): Newton iterations of the final solve.
        residual_norm (float): Largest scaled residual (≤ the tolerance, at most 1e-9).
        reason (StopReasonName): Why the solver stopped (an answer always has `converged`).
        continuation_steps (int): Continuation steps used (0: the direct solve converged).
        evaluations (int): Residual evaluations (each one aerodynamic evaluation).
    """

    converged: bool
    iterations: int
    residual_norm: float
    reason: StopReasonName
    continuation_steps: int
    evaluations: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        converged = self.converged

        iterations = self.iterations

        residual_norm = self.residual_norm

        reason = self.reason.value

        continuation_steps = self.continuation_steps

        evaluations = self.evaluations

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "converged": converged,
                "iterations": iterations,
                "residual_norm": residual_norm,
                "reason": reason,
                "continuation_steps": continuation_steps,
                "evaluations": evaluations,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        converged = d.pop("converged")

        iterations = d.pop("iterations")

        residual_norm = d.pop("residual_norm")

        reason = StopReasonName(d.pop("reason"))

        continuation_steps = d.pop("continuation_steps")

        evaluations = d.pop("evaluations")

        solver_report = cls(
            converged=converged,
            iterations=iterations,
            residual_norm=residual_norm,
            reason=reason,
            continuation_steps=continuation_steps,
            evaluations=evaluations,
        )

        solver_report.additional_properties = d
        return solver_report

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
