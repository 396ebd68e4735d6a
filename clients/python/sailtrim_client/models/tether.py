from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Tether")


@_attrs_define
class Tether:
    """The tether. With no mass and no diameter it is the thesis's straight,
    massless line; otherwise a steady cable with weight and drag in the local
    relative wind.

        Attributes:
            length_m (float): Length from the balloon to the sail's tether point, m (< 80 000).
            linear_density_kg_m (float | Unset): Mass per unit length, kg/m, at most 1 (default 0: massless).
            diameter_m (float | Unset): Line diameter (its drag reference), m, at most 0.1 (default 0: no drag).
            normal_drag_coefficient (float | Unset): Cross-flow drag coefficient on the diameter (default 1.2: a cylinder's
                subcritical plateau).
            tangential_drag_coefficient (float | Unset): Along-line friction coefficient on the diameter (default 0.02 ≈
                π·0.006).
            steps (int | Unset): RK4 steps of the cable march over its length, 10–5000 (default 200).
            compare_massless (bool | Unset): Also solve with a massless, dragless line and report the guidance the real one
                costs (one extra solve).
    """

    length_m: float
    linear_density_kg_m: float | Unset = UNSET
    diameter_m: float | Unset = UNSET
    normal_drag_coefficient: float | Unset = UNSET
    tangential_drag_coefficient: float | Unset = UNSET
    steps: int | Unset = UNSET
    compare_massless: bool | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        length_m = self.length_m

        linear_density_kg_m = self.linear_density_kg_m

        diameter_m = self.diameter_m

        normal_drag_coefficient = self.normal_drag_coefficient

        tangential_drag_coefficient = self.tangential_drag_coefficient

        steps = self.steps

        compare_massless = self.compare_massless

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "length_m": length_m,
            }
        )
        if linear_density_kg_m is not UNSET:
            field_dict["linear_density_kg_m"] = linear_density_kg_m
        if diameter_m is not UNSET:
            field_dict["diameter_m"] = diameter_m
        if normal_drag_coefficient is not UNSET:
            field_dict["normal_drag_coefficient"] = normal_drag_coefficient
        if tangential_drag_coefficient is not UNSET:
            field_dict["tangential_drag_coefficient"] = tangential_drag_coefficient
        if steps is not UNSET:
            field_dict["steps"] = steps
        if compare_massless is not UNSET:
            field_dict["compare_massless"] = compare_massless

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        length_m = d.pop("length_m")

        linear_density_kg_m = d.pop("linear_density_kg_m", UNSET)

        diameter_m = d.pop("diameter_m", UNSET)

        normal_drag_coefficient = d.pop("normal_drag_coefficient", UNSET)

        tangential_drag_coefficient = d.pop("tangential_drag_coefficient", UNSET)

        steps = d.pop("steps", UNSET)

        compare_massless = d.pop("compare_massless", UNSET)

        tether = cls(
            length_m=length_m,
            linear_density_kg_m=linear_density_kg_m,
            diameter_m=diameter_m,
            normal_drag_coefficient=normal_drag_coefficient,
            tangential_drag_coefficient=tangential_drag_coefficient,
            steps=steps,
            compare_massless=compare_massless,
        )

        return tether
