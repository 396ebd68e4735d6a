from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="Trim")


@_attrs_define
class Trim:
    """Trim of the sail.

    Attributes:
        alpha_deg (float): Lattice angle of attack (geometry axes, AVL's convention), degrees.
        beta_deg (float): Lattice sideslip (geometry axes, AVL's convention), degrees.
        elevator_deg (float): Elevator deflection, degrees (positive: trailing edge towards −z of the geometry).
        theta_x_deg (float): Roll of the span out of the vertical (3-2-1 attitude in the sail's wind frame), degrees.
        theta_y_deg (float): Rotation of the chord about the span (3-2-1 attitude), degrees (≈ −α).
        theta_z_deg (float): Fore–aft swing of the span (3-2-1 attitude), degrees.
        psi_deg (float): Heading of the sail's relative wind from the O frame's x axis, about up (O[c]W = Ry(ψ)),
            degrees.
        cl (float): Lift coefficient of the sail at the trim (the model's reference area).
        cd (float): Drag coefficient of the sail at the trim (induced + profile).
    """

    alpha_deg: float
    beta_deg: float
    elevator_deg: float
    theta_x_deg: float
    theta_y_deg: float
    theta_z_deg: float
    psi_deg: float
    cl: float
    cd: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        alpha_deg = self.alpha_deg

        beta_deg = self.beta_deg

        elevator_deg = self.elevator_deg

        theta_x_deg = self.theta_x_deg

        theta_y_deg = self.theta_y_deg

        theta_z_deg = self.theta_z_deg

        psi_deg = self.psi_deg

        cl = self.cl

        cd = self.cd

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "alpha_deg": alpha_deg,
                "beta_deg": beta_deg,
                "elevator_deg": elevator_deg,
                "theta_x_deg": theta_x_deg,
                "theta_y_deg": theta_y_deg,
                "theta_z_deg": theta_z_deg,
                "psi_deg": psi_deg,
                "CL": cl,
                "CD": cd,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        alpha_deg = d.pop("alpha_deg")

        beta_deg = d.pop("beta_deg")

        elevator_deg = d.pop("elevator_deg")

        theta_x_deg = d.pop("theta_x_deg")

        theta_y_deg = d.pop("theta_y_deg")

        theta_z_deg = d.pop("theta_z_deg")

        psi_deg = d.pop("psi_deg")

        cl = d.pop("CL")

        cd = d.pop("CD")

        trim = cls(
            alpha_deg=alpha_deg,
            beta_deg=beta_deg,
            elevator_deg=elevator_deg,
            theta_x_deg=theta_x_deg,
            theta_y_deg=theta_y_deg,
            theta_z_deg=theta_z_deg,
            psi_deg=psi_deg,
            cl=cl,
            cd=cd,
        )

        trim.additional_properties = d
        return trim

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
