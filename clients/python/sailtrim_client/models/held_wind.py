from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="HeldWind")


@_attrs_define
class HeldWind:
    """A point of the answer at which the wind is not data but held.

    Attributes:
        at (str): `balloon` or `sail` (its centre of mass).
        altitude_m (float): Its geometric altitude at the equilibrium, m.
        wind_of_altitude_m (float): The altitude whose wind was used there (the edge of the data), m.
    """

    at: str
    altitude_m: float
    wind_of_altitude_m: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        at = self.at

        altitude_m = self.altitude_m

        wind_of_altitude_m = self.wind_of_altitude_m

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "at": at,
                "altitude_m": altitude_m,
                "wind_of_altitude_m": wind_of_altitude_m,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        at = d.pop("at")

        altitude_m = d.pop("altitude_m")

        wind_of_altitude_m = d.pop("wind_of_altitude_m")

        held_wind = cls(
            at=at,
            altitude_m=altitude_m,
            wind_of_altitude_m=wind_of_altitude_m,
        )

        held_wind.additional_properties = d
        return held_wind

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
