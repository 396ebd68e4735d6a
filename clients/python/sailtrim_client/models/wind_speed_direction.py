from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="WindSpeedDirection")


@_attrs_define
class WindSpeedDirection:
    """A wind row as forecasts and soundings give it.

    Attributes:
        altitude_m (float): Geometric altitude, m (−1 000 to 86 000).
        speed_mps (float): Wind speed, m/s (≥ 0).
        direction_deg (float): Meteorological direction: where the wind blows FROM, degrees clockwise from north (270: a
            west wind, blowing towards the east).
    """

    altitude_m: float
    speed_mps: float
    direction_deg: float

    def to_dict(self) -> dict[str, Any]:
        altitude_m = self.altitude_m

        speed_mps = self.speed_mps

        direction_deg = self.direction_deg

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "altitude_m": altitude_m,
                "speed_mps": speed_mps,
                "direction_deg": direction_deg,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        altitude_m = d.pop("altitude_m")

        speed_mps = d.pop("speed_mps")

        direction_deg = d.pop("direction_deg")

        wind_speed_direction = cls(
            altitude_m=altitude_m,
            speed_mps=speed_mps,
            direction_deg=direction_deg,
        )

        return wind_speed_direction
