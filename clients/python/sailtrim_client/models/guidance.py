from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.side import Side

T = TypeVar("T", bound="Guidance")


@_attrs_define
class Guidance:
    """What the sail does for the balloon.

    Attributes:
        cross_wind_force_n (float): Tether pull on the balloon across the wind (O frame z: right of the wind looking
            downwind), N.
        along_wind_force_n (float): Tether pull on the balloon along the wind at the balloon (O frame x), N (negative:
            against the wind).
        tether_tension_n (float): Tension of the tether at the balloon, N.
        tether_force_on_balloon_n (list[float]): Tether force on the balloon, O frame [x along the wind, y up, z cross-
            wind], N.
        side (Side): Which side of the wind the sail pulls the balloon to, looking downwind.
    """

    cross_wind_force_n: float
    along_wind_force_n: float
    tether_tension_n: float
    tether_force_on_balloon_n: list[float]
    side: Side
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        cross_wind_force_n = self.cross_wind_force_n

        along_wind_force_n = self.along_wind_force_n

        tether_tension_n = self.tether_tension_n

        tether_force_on_balloon_n = self.tether_force_on_balloon_n

        side = self.side.value

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "cross_wind_force_n": cross_wind_force_n,
                "along_wind_force_n": along_wind_force_n,
                "tether_tension_n": tether_tension_n,
                "tether_force_on_balloon_n": tether_force_on_balloon_n,
                "side": side,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        cross_wind_force_n = d.pop("cross_wind_force_n")

        along_wind_force_n = d.pop("along_wind_force_n")

        tether_tension_n = d.pop("tether_tension_n")

        tether_force_on_balloon_n = cast(list[float], d.pop("tether_force_on_balloon_n"))

        side = Side(d.pop("side"))

        guidance = cls(
            cross_wind_force_n=cross_wind_force_n,
            along_wind_force_n=along_wind_force_n,
            tether_tension_n=tether_tension_n,
            tether_force_on_balloon_n=tether_force_on_balloon_n,
            side=side,
        )

        guidance.additional_properties = d
        return guidance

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
