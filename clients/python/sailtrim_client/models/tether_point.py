from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="TetherPoint")


@_attrs_define
class TetherPoint:
    """One point of the tether's shape.

    Attributes:
        altitude_m (float): Geometric altitude, m.
        along_wind_offset_m (float): Horizontal offset from the balloon along the wind (O frame x), m.
        cross_wind_offset_m (float): Horizontal offset from the balloon across the wind (O frame z), m.
    """

    altitude_m: float
    along_wind_offset_m: float
    cross_wind_offset_m: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        altitude_m = self.altitude_m

        along_wind_offset_m = self.along_wind_offset_m

        cross_wind_offset_m = self.cross_wind_offset_m

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "altitude_m": altitude_m,
                "along_wind_offset_m": along_wind_offset_m,
                "cross_wind_offset_m": cross_wind_offset_m,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        altitude_m = d.pop("altitude_m")

        along_wind_offset_m = d.pop("along_wind_offset_m")

        cross_wind_offset_m = d.pop("cross_wind_offset_m")

        tether_point = cls(
            altitude_m=altitude_m,
            along_wind_offset_m=along_wind_offset_m,
            cross_wind_offset_m=cross_wind_offset_m,
        )

        tether_point.additional_properties = d
        return tether_point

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
