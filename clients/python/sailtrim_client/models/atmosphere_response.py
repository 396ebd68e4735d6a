from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="AtmosphereResponse")


@_attrs_define
class AtmosphereResponse:
    """US Standard Atmosphere 1976 at one altitude.

    Attributes:
        altitude_m (float): Geometric altitude above mean sea level, m.
        geopotential_altitude_m (float): Geopotential altitude, m (the 1976 standard's independent variable).
        temperature_k (float): Molecular-scale temperature, K.
        pressure_pa (float): Static pressure, Pa.
        density_kg_m3 (float): Air density, kg/m³.
        dynamic_viscosity_pa_s (float): Dynamic viscosity by Sutherland's law, Pa·s.
        speed_of_sound_mps (float): Speed of sound, m/s.
        gravity_mps2 (float): Gravity at altitude, G·Me/(Re + h)², m/s².
    """

    altitude_m: float
    geopotential_altitude_m: float
    temperature_k: float
    pressure_pa: float
    density_kg_m3: float
    dynamic_viscosity_pa_s: float
    speed_of_sound_mps: float
    gravity_mps2: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        altitude_m = self.altitude_m

        geopotential_altitude_m = self.geopotential_altitude_m

        temperature_k = self.temperature_k

        pressure_pa = self.pressure_pa

        density_kg_m3 = self.density_kg_m3

        dynamic_viscosity_pa_s = self.dynamic_viscosity_pa_s

        speed_of_sound_mps = self.speed_of_sound_mps

        gravity_mps2 = self.gravity_mps2

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "altitude_m": altitude_m,
                "geopotential_altitude_m": geopotential_altitude_m,
                "temperature_k": temperature_k,
                "pressure_pa": pressure_pa,
                "density_kg_m3": density_kg_m3,
                "dynamic_viscosity_pa_s": dynamic_viscosity_pa_s,
                "speed_of_sound_mps": speed_of_sound_mps,
                "gravity_mps2": gravity_mps2,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        altitude_m = d.pop("altitude_m")

        geopotential_altitude_m = d.pop("geopotential_altitude_m")

        temperature_k = d.pop("temperature_k")

        pressure_pa = d.pop("pressure_pa")

        density_kg_m3 = d.pop("density_kg_m3")

        dynamic_viscosity_pa_s = d.pop("dynamic_viscosity_pa_s")

        speed_of_sound_mps = d.pop("speed_of_sound_mps")

        gravity_mps2 = d.pop("gravity_mps2")

        atmosphere_response = cls(
            altitude_m=altitude_m,
            geopotential_altitude_m=geopotential_altitude_m,
            temperature_k=temperature_k,
            pressure_pa=pressure_pa,
            density_kg_m3=density_kg_m3,
            dynamic_viscosity_pa_s=dynamic_viscosity_pa_s,
            speed_of_sound_mps=speed_of_sound_mps,
            gravity_mps2=gravity_mps2,
        )

        atmosphere_response.additional_properties = d
        return atmosphere_response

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
