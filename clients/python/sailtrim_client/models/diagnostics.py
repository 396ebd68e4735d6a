from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.reason import Reason
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.residuals import Residuals


T = TypeVar("T", bound="Diagnostics")


@_attrs_define
class Diagnostics:
    """What the solver knows of why a candidate has no equilibrium.

    Attributes:
        reason (Reason): Why a candidate has no equilibrium.
        iterations (int | None | Unset): Newton iterations spent, when Newton ran.
        residual_norm (float | None | Unset): Largest scaled residual at the last iterate, when finite.
        residuals (None | Residuals | Unset):
        vertical_pull_n (float | None | Unset): For a slack tether: the vertical pull on the balloon, N (≤ 0).
    """

    reason: Reason
    iterations: int | None | Unset = UNSET
    residual_norm: float | None | Unset = UNSET
    residuals: None | Residuals | Unset = UNSET
    vertical_pull_n: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.residuals import Residuals  # noqa: PLC0415

        reason = self.reason.value

        iterations: int | None | Unset
        if isinstance(self.iterations, Unset):
            iterations = UNSET
        else:
            iterations = self.iterations

        residual_norm: float | None | Unset
        if isinstance(self.residual_norm, Unset):
            residual_norm = UNSET
        else:
            residual_norm = self.residual_norm

        residuals: dict[str, Any] | None | Unset
        if isinstance(self.residuals, Unset):
            residuals = UNSET
        elif isinstance(self.residuals, Residuals):
            residuals = self.residuals.to_dict()
        else:
            residuals = self.residuals

        vertical_pull_n: float | None | Unset
        if isinstance(self.vertical_pull_n, Unset):
            vertical_pull_n = UNSET
        else:
            vertical_pull_n = self.vertical_pull_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "reason": reason,
            }
        )
        if iterations is not UNSET:
            field_dict["iterations"] = iterations
        if residual_norm is not UNSET:
            field_dict["residual_norm"] = residual_norm
        if residuals is not UNSET:
            field_dict["residuals"] = residuals
        if vertical_pull_n is not UNSET:
            field_dict["vertical_pull_n"] = vertical_pull_n

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.residuals import Residuals  # noqa: PLC0415

        d = dict(src_dict)
        reason = Reason(d.pop("reason"))

        def _parse_iterations(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        iterations = _parse_iterations(d.pop("iterations", UNSET))

        def _parse_residual_norm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        residual_norm = _parse_residual_norm(d.pop("residual_norm", UNSET))

        def _parse_residuals(data: object) -> None | Residuals | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                residuals_type_0 = Residuals.from_dict(data)

                return residuals_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Residuals | Unset, data)

        residuals = _parse_residuals(d.pop("residuals", UNSET))

        def _parse_vertical_pull_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        vertical_pull_n = _parse_vertical_pull_n(d.pop("vertical_pull_n", UNSET))

        diagnostics = cls(
            reason=reason,
            iterations=iterations,
            residual_norm=residual_norm,
            residuals=residuals,
            vertical_pull_n=vertical_pull_n,
        )

        diagnostics.additional_properties = d
        return diagnostics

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
