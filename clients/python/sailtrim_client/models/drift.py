from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="Drift")


@_attrs_define
class Drift:
    """The balloon's motion.

    Attributes:
        cross_wind_mps (float): Balloon velocity relative to its air, across the wind (O frame z), m/s.
        along_wind_mps (float): Balloon velocity relative to its air, along the wind (O frame x), m/s.
        ground_velocity_east_mps (float): Balloon velocity over the ground, east, m/s.
        ground_velocity_north_mps (float): Balloon velocity over the ground, north, m/s.
    """

    cross_wind_mps: float
    along_wind_mps: float
    ground_velocity_east_mps: float
    ground_velocity_north_mps: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        cross_wind_mps = self.cross_wind_mps

        along_wind_mps = self.along_wind_mps

        ground_velocity_east_mps = self.ground_velocity_east_mps

        ground_velocity_north_mps = self.ground_velocity_north_mps

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "cross_wind_mps": cross_wind_mps,
                "along_wind_mps": along_wind_mps,
                "ground_velocity_east_mps": ground_velocity_east_mps,
                "ground_velocity_north_mps": ground_velocity_north_mps,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        cross_wind_mps = d.pop("cross_wind_mps")

        along_wind_mps = d.pop("along_wind_mps")

        ground_velocity_east_mps = d.pop("ground_velocity_east_mps")

        ground_velocity_north_mps = d.pop("ground_velocity_north_mps")

        drift = cls(
            cross_wind_mps=cross_wind_mps,
            along_wind_mps=along_wind_mps,
            ground_velocity_east_mps=ground_velocity_east_mps,
            ground_velocity_north_mps=ground_velocity_north_mps,
        )

        drift.additional_properties = d
        return drift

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
