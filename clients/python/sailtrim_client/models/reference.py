from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="Reference")


@_attrs_define
class Reference:
    """
    Attributes:
        area_m2 (float): Reference area S of the coefficients, m².
        chord_m (float): Reference chord c (of Cm and q̂), m.
        span_m (float): Reference span b (of Cl, Cn, p̂ and r̂), m.
        point_m (list[float]): Moment reference point, geometry axes, m.
    """

    area_m2: float
    chord_m: float
    span_m: float
    point_m: list[float]

    def to_dict(self) -> dict[str, Any]:
        area_m2 = self.area_m2

        chord_m = self.chord_m

        span_m = self.span_m

        point_m = self.point_m

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "area_m2": area_m2,
                "chord_m": chord_m,
                "span_m": span_m,
                "point_m": point_m,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        area_m2 = d.pop("area_m2")

        chord_m = d.pop("chord_m")

        span_m = d.pop("span_m")

        point_m = cast(list[float], d.pop("point_m"))

        reference = cls(
            area_m2=area_m2,
            chord_m=chord_m,
            span_m=span_m,
            point_m=point_m,
        )

        return reference
