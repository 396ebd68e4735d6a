from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ClosedFormStability")


@_attrs_define
class ClosedFormStability:
    """Static stability with the tether (corrected eq 3.23).

    Attributes:
        neutral_point_x_m (float): Planform estimate (Helmbold per surface, tail in the wing's downwash), geometry x, m.
        effective_pivot_x_m (float): The sail pitches as if pivoted here, geometry x, m.
        static_margin (float): (x_np − x_eff)/c, > 0 stable.
        cg_limit_x_m (float): The centre of mass must lie ahead of (x below) this, geometry x, m.
        stable (bool): Statically stable in pitch.
    """

    neutral_point_x_m: float
    effective_pivot_x_m: float
    static_margin: float
    cg_limit_x_m: float
    stable: bool
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        neutral_point_x_m = self.neutral_point_x_m

        effective_pivot_x_m = self.effective_pivot_x_m

        static_margin = self.static_margin

        cg_limit_x_m = self.cg_limit_x_m

        stable = self.stable

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "neutral_point_x_m": neutral_point_x_m,
                "effective_pivot_x_m": effective_pivot_x_m,
                "static_margin": static_margin,
                "cg_limit_x_m": cg_limit_x_m,
                "stable": stable,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        neutral_point_x_m = d.pop("neutral_point_x_m")

        effective_pivot_x_m = d.pop("effective_pivot_x_m")

        static_margin = d.pop("static_margin")

        cg_limit_x_m = d.pop("cg_limit_x_m")

        stable = d.pop("stable")

        closed_form_stability = cls(
            neutral_point_x_m=neutral_point_x_m,
            effective_pivot_x_m=effective_pivot_x_m,
            static_margin=static_margin,
            cg_limit_x_m=cg_limit_x_m,
            stable=stable,
        )

        closed_form_stability.additional_properties = d
        return closed_form_stability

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
