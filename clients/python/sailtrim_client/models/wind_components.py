from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="WindComponents")


@_attrs_define
class WindComponents:
    """A wind row by components.

    Attributes:
        altitude_m (float): Geometric altitude, m (−1 000 to 86 000).
        east_mps (float): Wind towards the east, m/s.
        north_mps (float): Wind towards the north, m/s.
    """

    altitude_m: float
    east_mps: float
    north_mps: float

    def to_dict(self) -> dict[str, Any]:
        altitude_m = self.altitude_m

        east_mps = self.east_mps

        north_mps = self.north_mps

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "altitude_m": altitude_m,
                "east_mps": east_mps,
                "north_mps": north_mps,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        altitude_m = d.pop("altitude_m")

        east_mps = d.pop("east_mps")

        north_mps = d.pop("north_mps")

        wind_components = cls(
            altitude_m=altitude_m,
            east_mps=east_mps,
            north_mps=north_mps,
        )

        return wind_components
