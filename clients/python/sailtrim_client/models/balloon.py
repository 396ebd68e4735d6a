from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Balloon")


@_attrs_define
class Balloon:
    """The balloon: a constant-volume sphere. Give `mass_kg` or `float_altitude_m`,
    and `volume_m3` or `radius_m`.

        Attributes:
            mass_kg (float | None | Unset): Balloon + gondola + lift gas, sail excluded, kg.
            float_altitude_m (float | None | Unset): Choose the mass so that the balloon floats at this geometric altitude,
                m, with the sail hanging at zero lift (0–86 000).
            volume_m3 (float | None | Unset): Envelope volume, m³.
            radius_m (float | None | Unset): Radius of the spherical envelope, m (sets the volume and the drag area).
            drag_coefficient (float | Unset): Drag coefficient on the frontal area πR² (default 0.47, a sphere's subcritical
                value).
    """

    mass_kg: float | None | Unset = UNSET
    float_altitude_m: float | None | Unset = UNSET
    volume_m3: float | None | Unset = UNSET
    radius_m: float | None | Unset = UNSET
    drag_coefficient: float | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        mass_kg: float | None | Unset
        if isinstance(self.mass_kg, Unset):
            mass_kg = UNSET
        else:
            mass_kg = self.mass_kg

        float_altitude_m: float | None | Unset
        if isinstance(self.float_altitude_m, Unset):
            float_altitude_m = UNSET
        else:
            float_altitude_m = self.float_altitude_m

        volume_m3: float | None | Unset
        if isinstance(self.volume_m3, Unset):
            volume_m3 = UNSET
        else:
            volume_m3 = self.volume_m3

        radius_m: float | None | Unset
        if isinstance(self.radius_m, Unset):
            radius_m = UNSET
        else:
            radius_m = self.radius_m

        drag_coefficient = self.drag_coefficient

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if mass_kg is not UNSET:
            field_dict["mass_kg"] = mass_kg
        if float_altitude_m is not UNSET:
            field_dict["float_altitude_m"] = float_altitude_m
        if volume_m3 is not UNSET:
            field_dict["volume_m3"] = volume_m3
        if radius_m is not UNSET:
            field_dict["radius_m"] = radius_m
        if drag_coefficient is not UNSET:
            field_dict["drag_coefficient"] = drag_coefficient

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_mass_kg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        mass_kg = _parse_mass_kg(d.pop("mass_kg", UNSET))

        def _parse_float_altitude_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        float_altitude_m = _parse_float_altitude_m(d.pop("float_altitude_m", UNSET))

        def _parse_volume_m3(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        volume_m3 = _parse_volume_m3(d.pop("volume_m3", UNSET))

        def _parse_radius_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        radius_m = _parse_radius_m(d.pop("radius_m", UNSET))

        drag_coefficient = d.pop("drag_coefficient", UNSET)

        balloon = cls(
            mass_kg=mass_kg,
            float_altitude_m=float_altitude_m,
            volume_m3=volume_m3,
            radius_m=radius_m,
            drag_coefficient=drag_coefficient,
        )

        return balloon
