from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="State")


@_attrs_define
class State:
    """Where everything is, and the air there.

    Attributes:
        balloon_altitude_m (float): Geometric altitude of the balloon, m.
        sail_altitude_m (float): Geometric altitude of the sail's centre of mass, m.
        tether_point_altitude_m (float): Geometric altitude of the tether point, m.
        balloon_mass_kg (float): Balloon mass (given, or the one that floats at `float_altitude_m`), kg.
        balloon_volume_m3 (float): Balloon volume, m³.
        dynamic_pressure_pa (float): Dynamic pressure at the sail, Pa.
        airspeed_mps (float): Sail speed relative to its air, m/s.
        tether_inclination_deg (float): Angle from the vertical of the line from the balloon to the sail (a cable's
            chord), degrees.
        sail_offset_m (list[float]): Horizontal offset of the tether point from the balloon, O frame [along wind, cross
            wind], m.
        chord_reynolds_number (float): ρ·V·c_ref/μ at the sail.
        mach (float): Mach number of the sail's airspeed at its altitude.
        wind_at_balloon_mps (list[float]): Wind at the balloon [east, north], m/s.
        wind_at_sail_mps (list[float]): Wind at the sail [east, north], m/s.
    """

    balloon_altitude_m: float
    sail_altitude_m: float
    tether_point_altitude_m: float
    balloon_mass_kg: float
    balloon_volume_m3: float
    dynamic_pressure_pa: float
    airspeed_mps: float
    tether_inclination_deg: float
    sail_offset_m: list[float]
    chord_reynolds_number: float
    mach: float
    wind_at_balloon_mps: list[float]
    wind_at_sail_mps: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        balloon_altitude_m = self.balloon_altitude_m

        sail_altitude_m = self.sail_altitude_m

        tether_point_altitude_m = self.tether_point_altitude_m

        balloon_mass_kg = self.balloon_mass_kg

        balloon_volume_m3 = self.balloon_volume_m3

        dynamic_pressure_pa = self.dynamic_pressure_pa

        airspeed_mps = self.airspeed_mps

        tether_inclination_deg = self.tether_inclination_deg

        sail_offset_m = self.sail_offset_m

        chord_reynolds_number = self.chord_reynolds_number

        mach = self.mach

        wind_at_balloon_mps = self.wind_at_balloon_mps

        wind_at_sail_mps = self.wind_at_sail_mps

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "balloon_altitude_m": balloon_altitude_m,
                "sail_altitude_m": sail_altitude_m,
                "tether_point_altitude_m": tether_point_altitude_m,
                "balloon_mass_kg": balloon_mass_kg,
                "balloon_volume_m3": balloon_volume_m3,
                "dynamic_pressure_pa": dynamic_pressure_pa,
                "airspeed_mps": airspeed_mps,
                "tether_inclination_deg": tether_inclination_deg,
                "sail_offset_m": sail_offset_m,
                "chord_reynolds_number": chord_reynolds_number,
                "mach": mach,
                "wind_at_balloon_mps": wind_at_balloon_mps,
                "wind_at_sail_mps": wind_at_sail_mps,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        balloon_altitude_m = d.pop("balloon_altitude_m")

        sail_altitude_m = d.pop("sail_altitude_m")

        tether_point_altitude_m = d.pop("tether_point_altitude_m")

        balloon_mass_kg = d.pop("balloon_mass_kg")

        balloon_volume_m3 = d.pop("balloon_volume_m3")

        dynamic_pressure_pa = d.pop("dynamic_pressure_pa")

        airspeed_mps = d.pop("airspeed_mps")

        tether_inclination_deg = d.pop("tether_inclination_deg")

        sail_offset_m = cast(list[float], d.pop("sail_offset_m"))

        chord_reynolds_number = d.pop("chord_reynolds_number")

        mach = d.pop("mach")

        wind_at_balloon_mps = cast(list[float], d.pop("wind_at_balloon_mps"))

        wind_at_sail_mps = cast(list[float], d.pop("wind_at_sail_mps"))

        state = cls(
            balloon_altitude_m=balloon_altitude_m,
            sail_altitude_m=sail_altitude_m,
            tether_point_altitude_m=tether_point_altitude_m,
            balloon_mass_kg=balloon_mass_kg,
            balloon_volume_m3=balloon_volume_m3,
            dynamic_pressure_pa=dynamic_pressure_pa,
            airspeed_mps=airspeed_mps,
            tether_inclination_deg=tether_inclination_deg,
            sail_offset_m=sail_offset_m,
            chord_reynolds_number=chord_reynolds_number,
            mach=mach,
            wind_at_balloon_mps=wind_at_balloon_mps,
            wind_at_sail_mps=wind_at_sail_mps,
        )

        state.additional_properties = d
        return state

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
