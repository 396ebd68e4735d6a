from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="SimulationSample")


@_attrs_define
class SimulationSample:
    """One recorded instant of a simulation.

    Attributes:
        time_s (float): Time from the start, s.
        state (list[float]): Offsets from the trim, one per entry of `state_names`, in the units those names carry.
        alpha_deg (float): Angle of attack of the sail, geometry axes, degrees.
        beta_deg (float): Sideslip of the sail, geometry axes, degrees.
        airspeed_mps (float): Sail speed relative to its air, m/s.
        dynamic_pressure_pa (float): Dynamic pressure at the sail, Pa.
        tension_n (float): Tether tension, N.
        sail_altitude_m (float): Geometric altitude of the sail's centre of mass, m.
        balloon_altitude_m (float): Geometric altitude of the balloon, m.
    """

    time_s: float
    state: list[float]
    alpha_deg: float
    beta_deg: float
    airspeed_mps: float
    dynamic_pressure_pa: float
    tension_n: float
    sail_altitude_m: float
    balloon_altitude_m: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        time_s = self.time_s

        state = self.state

        alpha_deg = self.alpha_deg

        beta_deg = self.beta_deg

        airspeed_mps = self.airspeed_mps

        dynamic_pressure_pa = self.dynamic_pressure_pa

        tension_n = self.tension_n

        sail_altitude_m = self.sail_altitude_m

        balloon_altitude_m = self.balloon_altitude_m

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "time_s": time_s,
                "state": state,
                "alpha_deg": alpha_deg,
                "beta_deg": beta_deg,
                "airspeed_mps": airspeed_mps,
                "dynamic_pressure_pa": dynamic_pressure_pa,
                "tension_n": tension_n,
                "sail_altitude_m": sail_altitude_m,
                "balloon_altitude_m": balloon_altitude_m,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        time_s = d.pop("time_s")

        state = cast(list[float], d.pop("state"))

        alpha_deg = d.pop("alpha_deg")

        beta_deg = d.pop("beta_deg")

        airspeed_mps = d.pop("airspeed_mps")

        dynamic_pressure_pa = d.pop("dynamic_pressure_pa")

        tension_n = d.pop("tension_n")

        sail_altitude_m = d.pop("sail_altitude_m")

        balloon_altitude_m = d.pop("balloon_altitude_m")

        simulation_sample = cls(
            time_s=time_s,
            state=state,
            alpha_deg=alpha_deg,
            beta_deg=beta_deg,
            airspeed_mps=airspeed_mps,
            dynamic_pressure_pa=dynamic_pressure_pa,
            tension_n=tension_n,
            sail_altitude_m=sail_altitude_m,
            balloon_altitude_m=balloon_altitude_m,
        )

        simulation_sample.additional_properties = d
        return simulation_sample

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
