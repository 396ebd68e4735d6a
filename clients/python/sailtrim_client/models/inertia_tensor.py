from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="InertiaTensor")


@_attrs_define
class InertiaTensor:
    """The sail's inertia tensor about its centre of mass, geometry axes (x aft,
    y from the root to the tip, z normal), kg·m². Products of inertia in AVL's
    convention: `ixy = ∫x·y dm`, so the tensor is
    `[[ixx, −ixy, −ixz], [−ixy, iyy, −iyz], [−ixz, −iyz, izz]]`.

        Attributes:
            ixx (float): Moment of inertia about the chordwise axis x, kg·m².
            iyy (float): Moment of inertia about the spanwise axis y, kg·m².
            izz (float): Moment of inertia about the normal axis z, kg·m².
            ixy (float | Unset): Product of inertia ∫x·y dm, kg·m².
            ixz (float | Unset): Product of inertia ∫x·z dm, kg·m².
            iyz (float | Unset): Product of inertia ∫y·z dm, kg·m².
    """

    ixx: float
    iyy: float
    izz: float
    ixy: float | Unset = UNSET
    ixz: float | Unset = UNSET
    iyz: float | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        ixx = self.ixx

        iyy = self.iyy

        izz = self.izz

        ixy = self.ixy

        ixz = self.ixz

        iyz = self.iyz

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "ixx": ixx,
                "iyy": iyy,
                "izz": izz,
            }
        )
        if ixy is not UNSET:
            field_dict["ixy"] = ixy
        if ixz is not UNSET:
            field_dict["ixz"] = ixz
        if iyz is not UNSET:
            field_dict["iyz"] = iyz

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        ixx = d.pop("ixx")

        iyy = d.pop("iyy")

        izz = d.pop("izz")

        ixy = d.pop("ixy", UNSET)

        ixz = d.pop("ixz", UNSET)

        iyz = d.pop("iyz", UNSET)

        inertia_tensor = cls(
            ixx=ixx,
            iyy=iyy,
            izz=izz,
            ixy=ixy,
            ixz=ixz,
            iyz=iyz,
        )

        return inertia_tensor
