from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ModeComponent")


@_attrs_define
class ModeComponent:
    """One displacement component of a mode.

    Attributes:
        state (str): The state, with its unit in its name (e.g. `tether_angle_downwind_deg`).
        unit (str): The state's unit (`deg`, `m`).
        value (list[float]): The eigenvector's component [real, imaginary] in `unit`, the vector scaled so that its
            largest displacement (in metres of motion of a material point) is 1 m.
        relative_magnitude (float): Size relative to the largest component, in metres of motion of a material point
            (tether angle × length; sail rotation × half span, or × chord about the span); 1 for the largest.
        phase_deg (float): Phase relative to the largest component, degrees.
    """

    state: str
    unit: str
    value: list[float]
    relative_magnitude: float
    phase_deg: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        state = self.state

        unit = self.unit

        value = self.value

        relative_magnitude = self.relative_magnitude

        phase_deg = self.phase_deg

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "state": state,
                "unit": unit,
                "value": value,
                "relative_magnitude": relative_magnitude,
                "phase_deg": phase_deg,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        state = d.pop("state")

        unit = d.pop("unit")

        value = cast(list[float], d.pop("value"))

        relative_magnitude = d.pop("relative_magnitude")

        phase_deg = d.pop("phase_deg")

        mode_component = cls(
            state=state,
            unit=unit,
            value=value,
            relative_magnitude=relative_magnitude,
            phase_deg=phase_deg,
        )

        mode_component.additional_properties = d
        return mode_component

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
