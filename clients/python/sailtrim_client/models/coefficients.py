from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="Coefficients")


@_attrs_define
class Coefficients:
    """Coefficients on the wire (AVL's names and conventions).

    Attributes:
        CL (float): Lift, normal to the freestream in the x–z plane (stability axes).
        cd (float): Total drag along the freestream: Trefftz induced + profile.
        c_di (float): Induced drag, Trefftz plane.
        c_di_near_field (float): Induced drag from the near-field forces (for comparison).
        cd_profile (float): Profile drag from the polars.
        cy (float): Side force along +y.
        Cl (float): Rolling moment, body axes (x forward), about the reference point.
        cm (float): Pitching moment, nose up positive.
        cn (float): Yawing moment, body axes (z down).
    """

    CL: float
    cd: float
    c_di: float
    c_di_near_field: float
    cd_profile: float
    cy: float
    Cl: float
    cm: float
    cn: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        CL = self.CL

        cd = self.cd

        c_di = self.c_di

        c_di_near_field = self.c_di_near_field

        cd_profile = self.cd_profile

        cy = self.cy

        Cl = self.Cl

        cm = self.cm

        cn = self.cn

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "CL": CL,
                "CD": cd,
                "CDi": c_di,
                "CDi_near_field": c_di_near_field,
                "CD_profile": cd_profile,
                "CY": cy,
                "Cl": Cl,
                "Cm": cm,
                "Cn": cn,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        CL = d.pop("CL")

        cd = d.pop("CD")

        c_di = d.pop("CDi")

        c_di_near_field = d.pop("CDi_near_field")

        cd_profile = d.pop("CD_profile")

        cy = d.pop("CY")

        Cl = d.pop("Cl")

        cm = d.pop("Cm")

        cn = d.pop("Cn")

        coefficients = cls(
            CL=CL,
            cd=cd,
            c_di=c_di,
            c_di_near_field=c_di_near_field,
            cd_profile=cd_profile,
            cy=cy,
            Cl=Cl,
            cm=cm,
            cn=cn,
        )

        coefficients.additional_properties = d
        return coefficients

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
