from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="Strip")


@_attrs_define
class Strip:
    """One strip of the span loading.

    Attributes:
        surface (int): Surface name index into `surfaces`.
        position_m (list[float]): Quarter-chord point at mid-strip, geometry axes, m.
        chord_m (float): Strip chord, m.
        width_m (float): Strip width across the span, m.
        cl (float): Section lift coefficient 2Γ/(V·c).
        c_cl_m (float): Span loading c·cl, m.
        cd_profile (float): Section profile drag coefficient from the surface's polar.
    """

    surface: int
    position_m: list[float]
    chord_m: float
    width_m: float
    cl: float
    c_cl_m: float
    cd_profile: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        surface = self.surface

        position_m = self.position_m

        chord_m = self.chord_m

        width_m = self.width_m

        cl = self.cl

        c_cl_m = self.c_cl_m

        cd_profile = self.cd_profile

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "surface": surface,
                "position_m": position_m,
                "chord_m": chord_m,
                "width_m": width_m,
                "cl": cl,
                "c_cl_m": c_cl_m,
                "cd_profile": cd_profile,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        surface = d.pop("surface")

        position_m = cast(list[float], d.pop("position_m"))

        chord_m = d.pop("chord_m")

        width_m = d.pop("width_m")

        cl = d.pop("cl")

        c_cl_m = d.pop("c_cl_m")

        cd_profile = d.pop("cd_profile")

        strip = cls(
            surface=surface,
            position_m=position_m,
            chord_m=chord_m,
            width_m=width_m,
            cl=cl,
            c_cl_m=c_cl_m,
            cd_profile=cd_profile,
        )

        strip.additional_properties = d
        return strip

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
