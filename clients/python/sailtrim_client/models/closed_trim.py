from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ClosedTrim")


@_attrs_define
class ClosedTrim:
    """The 2-D trim at one lift.

    Attributes:
        lift_n (float): Lift L, N (positive towards the right of the wind).
        cl (float): L/(q·S) on the reference area.
        theta_x_deg (float): Roll of the span from the vertical, degrees.
        guidance_force_n (float): T_zo: the tether's cross-wind pull on the balloon, N.
        tether_vertical_load_n (float): T_yo: the tether's vertical load, N (≥ 0 for a taut tether).
        tether_tension_n (float): Tether tension √(T_zo² + T_yo²), N.
        cross_wind_drift_mps (float): Cross-wind drift the guidance buys against the balloon's drag, m/s.
    """

    lift_n: float
    cl: float
    theta_x_deg: float
    guidance_force_n: float
    tether_vertical_load_n: float
    tether_tension_n: float
    cross_wind_drift_mps: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        lift_n = self.lift_n

        cl = self.cl

        theta_x_deg = self.theta_x_deg

        guidance_force_n = self.guidance_force_n

        tether_vertical_load_n = self.tether_vertical_load_n

        tether_tension_n = self.tether_tension_n

        cross_wind_drift_mps = self.cross_wind_drift_mps

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "lift_n": lift_n,
                "CL": cl,
                "theta_x_deg": theta_x_deg,
                "guidance_force_n": guidance_force_n,
                "tether_vertical_load_n": tether_vertical_load_n,
                "tether_tension_n": tether_tension_n,
                "cross_wind_drift_mps": cross_wind_drift_mps,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        lift_n = d.pop("lift_n")

        cl = d.pop("CL")

        theta_x_deg = d.pop("theta_x_deg")

        guidance_force_n = d.pop("guidance_force_n")

        tether_vertical_load_n = d.pop("tether_vertical_load_n")

        tether_tension_n = d.pop("tether_tension_n")

        cross_wind_drift_mps = d.pop("cross_wind_drift_mps")

        closed_trim = cls(
            lift_n=lift_n,
            cl=cl,
            theta_x_deg=theta_x_deg,
            guidance_force_n=guidance_force_n,
            tether_vertical_load_n=tether_vertical_load_n,
            tether_tension_n=tether_tension_n,
            cross_wind_drift_mps=cross_wind_drift_mps,
        )

        closed_trim.additional_properties = d
        return closed_trim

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
