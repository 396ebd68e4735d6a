from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Constants")


@_attrs_define
class Constants:
    """Gravity constants (thesis eq 4.7: g = G·Me/(Re + h)²).

    Attributes:
        gravitational_constant (float | None | Unset): Newtonian constant of gravitation G, m³/(kg·s²) (default
            6.67430e-11).
        earth_mass_kg (float | None | Unset): Mass of the Earth Me, kg (default 5.9722e24).
        earth_radius_m (float | None | Unset): Radius from which altitude is measured, Re, m (default 6.371e6).
    """

    gravitational_constant: float | None | Unset = UNSET
    earth_mass_kg: float | None | Unset = UNSET
    earth_radius_m: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        gravitational_constant: float | None | Unset
        if isinstance(self.gravitational_constant, Unset):
            gravitational_constant = UNSET
        else:
            gravitational_constant = self.gravitational_constant

        earth_mass_kg: float | None | Unset
        if isinstance(self.earth_mass_kg, Unset):
            earth_mass_kg = UNSET
        else:
            earth_mass_kg = self.earth_mass_kg

        earth_radius_m: float | None | Unset
        if isinstance(self.earth_radius_m, Unset):
            earth_radius_m = UNSET
        else:
            earth_radius_m = self.earth_radius_m

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if gravitational_constant is not UNSET:
            field_dict["gravitational_constant"] = gravitational_constant
        if earth_mass_kg is not UNSET:
            field_dict["earth_mass_kg"] = earth_mass_kg
        if earth_radius_m is not UNSET:
            field_dict["earth_radius_m"] = earth_radius_m

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_gravitational_constant(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        gravitational_constant = _parse_gravitational_constant(d.pop("gravitational_constant", UNSET))

        def _parse_earth_mass_kg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        earth_mass_kg = _parse_earth_mass_kg(d.pop("earth_mass_kg", UNSET))

        def _parse_earth_radius_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        earth_radius_m = _parse_earth_radius_m(d.pop("earth_radius_m", UNSET))

        constants = cls(
            gravitational_constant=gravitational_constant,
            earth_mass_kg=earth_mass_kg,
            earth_radius_m=earth_radius_m,
        )

        return constants
