from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="AeroDerivatives")


@_attrs_define
class AeroDerivatives:
    """The lattice's exact stability and control derivatives at a condition
    (AVL's names and axes: coefficients as in [`Coefficients`], rates
    normalised in stability axes). Control derivatives are the extra
    properties `{coefficient}_{control}_per_deg`, per degree of the control.

        Attributes:
            CL_alpha_per_rad (float): dCL/dα: the lift coefficient's derivative, per rad.
            cd_alpha_per_rad (float): dCD/dα: the drag coefficient's derivative, per rad.
            cy_alpha_per_rad (float): dCY/dα: the side-force coefficient's derivative, per rad.
            Cl_alpha_per_rad (float): dCl/dα: the rolling-moment coefficient's derivative, per rad.
            cm_alpha_per_rad (float): dCm/dα: the pitching-moment coefficient's derivative, per rad.
            cn_alpha_per_rad (float): dCn/dα: the yawing-moment coefficient's derivative, per rad.
            CL_beta_per_rad (float): dCL/dβ: the lift coefficient's derivative, per rad.
            cd_beta_per_rad (float): dCD/dβ: the drag coefficient's derivative, per rad.
            cy_beta_per_rad (float): dCY/dβ: the side-force coefficient's derivative, per rad.
            Cl_beta_per_rad (float): dCl/dβ: the rolling-moment coefficient's derivative, per rad.
            cm_beta_per_rad (float): dCm/dβ: the pitching-moment coefficient's derivative, per rad.
            cn_beta_per_rad (float): dCn/dβ: the yawing-moment coefficient's derivative, per rad.
            CL_p (float): dCL/dp̂: the lift coefficient's derivative, per unit p̂.
            cd_p (float): dCD/dp̂: the drag coefficient's derivative, per unit p̂.
            cy_p (float): dCY/dp̂: the side-force coefficient's derivative, per unit p̂.
            Cl_p (float): dCl/dp̂: the rolling-moment coefficient's derivative, per unit p̂.
            cm_p (float): dCm/dp̂: the pitching-moment coefficient's derivative, per unit p̂.
            cn_p (float): dCn/dp̂: the yawing-moment coefficient's derivative, per unit p̂.
            CL_q (float): dCL/dq̂: the lift coefficient's derivative, per unit q̂.
            cd_q (float): dCD/dq̂: the drag coefficient's derivative, per unit q̂.
            cy_q (float): dCY/dq̂: the side-force coefficient's derivative, per unit q̂.
            Cl_q (float): dCl/dq̂: the rolling-moment coefficient's derivative, per unit q̂.
            cm_q (float): dCm/dq̂: the pitching-moment coefficient's derivative, per unit q̂.
            cn_q (float): dCn/dq̂: the yawing-moment coefficient's derivative, per unit q̂.
            CL_r (float): dCL/dr̂: the lift coefficient's derivative, per unit r̂.
            cd_r (float): dCD/dr̂: the drag coefficient's derivative, per unit r̂.
            cy_r (float): dCY/dr̂: the side-force coefficient's derivative, per unit r̂.
            Cl_r (float): dCl/dr̂: the rolling-moment coefficient's derivative, per unit r̂.
            cm_r (float): dCm/dr̂: the pitching-moment coefficient's derivative, per unit r̂.
            cn_r (float): dCn/dr̂: the yawing-moment coefficient's derivative, per unit r̂.
    """

    CL_alpha_per_rad: float
    cd_alpha_per_rad: float
    cy_alpha_per_rad: float
    Cl_alpha_per_rad: float
    cm_alpha_per_rad: float
    cn_alpha_per_rad: float
    CL_beta_per_rad: float
    cd_beta_per_rad: float
    cy_beta_per_rad: float
    Cl_beta_per_rad: float
    cm_beta_per_rad: float
    cn_beta_per_rad: float
    CL_p: float
    cd_p: float
    cy_p: float
    Cl_p: float
    cm_p: float
    cn_p: float
    CL_q: float
    cd_q: float
    cy_q: float
    Cl_q: float
    cm_q: float
    cn_q: float
    CL_r: float
    cd_r: float
    cy_r: float
    Cl_r: float
    cm_r: float
    cn_r: float
    additional_properties: dict[str, float] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        CL_alpha_per_rad = self.CL_alpha_per_rad

        cd_alpha_per_rad = self.cd_alpha_per_rad

        cy_alpha_per_rad = self.cy_alpha_per_rad

        Cl_alpha_per_rad = self.Cl_alpha_per_rad

        cm_alpha_per_rad = self.cm_alpha_per_rad

        cn_alpha_per_rad = self.cn_alpha_per_rad

        CL_beta_per_rad = self.CL_beta_per_rad

        cd_beta_per_rad = self.cd_beta_per_rad

        cy_beta_per_rad = self.cy_beta_per_rad

        Cl_beta_per_rad = self.Cl_beta_per_rad

        cm_beta_per_rad = self.cm_beta_per_rad

        cn_beta_per_rad = self.cn_beta_per_rad

        CL_p = self.CL_p

        cd_p = self.cd_p

        cy_p = self.cy_p

        Cl_p = self.Cl_p

        cm_p = self.cm_p

        cn_p = self.cn_p

        CL_q = self.CL_q

        cd_q = self.cd_q

        cy_q = self.cy_q

        Cl_q = self.Cl_q

        cm_q = self.cm_q

        cn_q = self.cn_q

        CL_r = self.CL_r

        cd_r = self.cd_r

        cy_r = self.cy_r

        Cl_r = self.Cl_r

        cm_r = self.cm_r

        cn_r = self.cn_r

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "CL_alpha_per_rad": CL_alpha_per_rad,
                "CD_alpha_per_rad": cd_alpha_per_rad,
                "CY_alpha_per_rad": cy_alpha_per_rad,
                "Cl_alpha_per_rad": Cl_alpha_per_rad,
                "Cm_alpha_per_rad": cm_alpha_per_rad,
                "Cn_alpha_per_rad": cn_alpha_per_rad,
                "CL_beta_per_rad": CL_beta_per_rad,
                "CD_beta_per_rad": cd_beta_per_rad,
                "CY_beta_per_rad": cy_beta_per_rad,
                "Cl_beta_per_rad": Cl_beta_per_rad,
                "Cm_beta_per_rad": cm_beta_per_rad,
                "Cn_beta_per_rad": cn_beta_per_rad,
                "CL_p": CL_p,
                "CD_p": cd_p,
                "CY_p": cy_p,
                "Cl_p": Cl_p,
                "Cm_p": cm_p,
                "Cn_p": cn_p,
                "CL_q": CL_q,
                "CD_q": cd_q,
                "CY_q": cy_q,
                "Cl_q": Cl_q,
                "Cm_q": cm_q,
                "Cn_q": cn_q,
                "CL_r": CL_r,
                "CD_r": cd_r,
                "CY_r": cy_r,
                "Cl_r": Cl_r,
                "Cm_r": cm_r,
                "Cn_r": cn_r,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        CL_alpha_per_rad = d.pop("CL_alpha_per_rad")

        cd_alpha_per_rad = d.pop("CD_alpha_per_rad")

        cy_alpha_per_rad = d.pop("CY_alpha_per_rad")

        Cl_alpha_per_rad = d.pop("Cl_alpha_per_rad")

        cm_alpha_per_rad = d.pop("Cm_alpha_per_rad")

        cn_alpha_per_rad = d.pop("Cn_alpha_per_rad")

        CL_beta_per_rad = d.pop("CL_beta_per_rad")

        cd_beta_per_rad = d.pop("CD_beta_per_rad")

        cy_beta_per_rad = d.pop("CY_beta_per_rad")

        Cl_beta_per_rad = d.pop("Cl_beta_per_rad")

        cm_beta_per_rad = d.pop("Cm_beta_per_rad")

        cn_beta_per_rad = d.pop("Cn_beta_per_rad")

        CL_p = d.pop("CL_p")

        cd_p = d.pop("CD_p")

        cy_p = d.pop("CY_p")

        Cl_p = d.pop("Cl_p")

        cm_p = d.pop("Cm_p")

        cn_p = d.pop("Cn_p")

        CL_q = d.pop("CL_q")

        cd_q = d.pop("CD_q")

        cy_q = d.pop("CY_q")

        Cl_q = d.pop("Cl_q")

        cm_q = d.pop("Cm_q")

        cn_q = d.pop("Cn_q")

        CL_r = d.pop("CL_r")

        cd_r = d.pop("CD_r")

        cy_r = d.pop("CY_r")

        Cl_r = d.pop("Cl_r")

        cm_r = d.pop("Cm_r")

        cn_r = d.pop("Cn_r")

        aero_derivatives = cls(
            CL_alpha_per_rad=CL_alpha_per_rad,
            cd_alpha_per_rad=cd_alpha_per_rad,
            cy_alpha_per_rad=cy_alpha_per_rad,
            Cl_alpha_per_rad=Cl_alpha_per_rad,
            cm_alpha_per_rad=cm_alpha_per_rad,
            cn_alpha_per_rad=cn_alpha_per_rad,
            CL_beta_per_rad=CL_beta_per_rad,
            cd_beta_per_rad=cd_beta_per_rad,
            cy_beta_per_rad=cy_beta_per_rad,
            Cl_beta_per_rad=Cl_beta_per_rad,
            cm_beta_per_rad=cm_beta_per_rad,
            cn_beta_per_rad=cn_beta_per_rad,
            CL_p=CL_p,
            cd_p=cd_p,
            cy_p=cy_p,
            Cl_p=Cl_p,
            cm_p=cm_p,
            cn_p=cn_p,
            CL_q=CL_q,
            cd_q=cd_q,
            cy_q=cy_q,
            Cl_q=Cl_q,
            cm_q=cm_q,
            cn_q=cn_q,
            CL_r=CL_r,
            cd_r=cd_r,
            cy_r=cy_r,
            Cl_r=Cl_r,
            cm_r=cm_r,
            cn_r=cn_r,
        )

        aero_derivatives.additional_properties = d
        return aero_derivatives

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> float:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: float) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
