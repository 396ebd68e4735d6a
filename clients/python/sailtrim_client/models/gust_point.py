from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="GustPoint")


@_attrs_define
class GustPoint:
    """One point of a gust: a uniform wind increment, linear between points, held before the first and after the last.

    Attributes:
        time_s (float): Time from the start, s (strictly increasing).
        east_mps (float | Unset): Wind increment towards the east, m/s.
        north_mps (float | Unset): Wind increment towards the north, m/s.
        up_mps (float | Unset): Wind increment upwards, m/s.
    """

    time_s: float
    east_mps: float | Unset = UNSET
    north_mps: float | Unset = UNSET
    up_mps: float | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        time_s = self.time_s

        east_mps = self.east_mps

        north_mps = self.north_mps

        up_mps = self.up_mps

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "time_s": time_s,
            }
        )
        if east_mps is not UNSET:
            field_dict["east_mps"] = east_mps
        if north_mps is not UNSET:
            field_dict["north_mps"] = north_mps
        if up_mps is not UNSET:
            field_dict["up_mps"] = up_mps

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        time_s = d.pop("time_s")

        east_mps = d.pop("east_mps", UNSET)

        north_mps = d.pop("north_mps", UNSET)

        up_mps = d.pop("up_mps", UNSET)

        gust_point = cls(
            time_s=time_s,
            east_mps=east_mps,
            north_mps=north_mps,
            up_mps=up_mps,
        )

        return gust_point
