from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="Stability")


@_attrs_define
class Stability:
    """Static stability at the equilibrium.

    Attributes:
        static_margin (float): Full model: −Cm_α(total)/CL_α with roll and yaw re-trimmed, in reference chords; > 0
            stable.
        closed_form_static_margin (float): Tether-corrected closed form (physics.md §8): (x_np − x_eff)/c; > 0 stable.
        cm_alpha_per_rad (float): d(total pitching moment about the CM, aero + tether)/dα / (q·S·c), per rad.
        cl_alpha_per_rad (float): dCL/dα of the aerodynamics at the trim, per rad.
        neutral_point_x_m (float): Neutral point of the aerodynamics alone, geometry x, m.
        effective_pivot_x_m (float): Pivot the tethered sail pitches about, x_eff, geometry x, m.
        lift_arm_m (float): Spanwise distance from the tether point to the centre of lift, m.
        mass_arm_m (float): Spanwise distance from the tether point to the centre of mass, m.
        stiffness_nm_per_rad (list[list[float]]): K = −∂M/∂φ, N·m/rad, body axes (x forward along the chord, y up the
            span, z normal); rows moment, columns rotation.
        stiffness_eigenvalues (list[list[float]]): Eigenvalues of K as [real, imaginary], N·m/rad, by increasing real
            part.
        stable (bool): Statically stable in all three axes (every eigenvalue's real part > 0).
        dynamically_stable (bool | None | Unset): Every mode of the motion about the trim that is not neutral decays
            (`dynamics.modes`); null when dynamics were not requested or could not be computed.
    """

    static_margin: float
    closed_form_static_margin: float
    cm_alpha_per_rad: float
    cl_alpha_per_rad: float
    neutral_point_x_m: float
    effective_pivot_x_m: float
    lift_arm_m: float
    mass_arm_m: float
    stiffness_nm_per_rad: list[list[float]]
    stiffness_eigenvalues: list[list[float]]
    stable: bool
    dynamically_stable: bool | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        static_margin = self.static_margin

        closed_form_static_margin = self.closed_form_static_margin

        cm_alpha_per_rad = self.cm_alpha_per_rad

        cl_alpha_per_rad = self.cl_alpha_per_rad

        neutral_point_x_m = self.neutral_point_x_m

        effective_pivot_x_m = self.effective_pivot_x_m

        lift_arm_m = self.lift_arm_m

        mass_arm_m = self.mass_arm_m

        stiffness_nm_per_rad = []
        for stiffness_nm_per_rad_item_data in self.stiffness_nm_per_rad:
            stiffness_nm_per_rad_item = stiffness_nm_per_rad_item_data

            stiffness_nm_per_rad.append(stiffness_nm_per_rad_item)

        stiffness_eigenvalues = []
        for stiffness_eigenvalues_item_data in self.stiffness_eigenvalues:
            stiffness_eigenvalues_item = stiffness_eigenvalues_item_data

            stiffness_eigenvalues.append(stiffness_eigenvalues_item)

        stable = self.stable

        dynamically_stable: bool | None | Unset
        if isinstance(self.dynamically_stable, Unset):
            dynamically_stable = UNSET
        else:
            dynamically_stable = self.dynamically_stable

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "static_margin": static_margin,
                "closed_form_static_margin": closed_form_static_margin,
                "cm_alpha_per_rad": cm_alpha_per_rad,
                "cl_alpha_per_rad": cl_alpha_per_rad,
                "neutral_point_x_m": neutral_point_x_m,
                "effective_pivot_x_m": effective_pivot_x_m,
                "lift_arm_m": lift_arm_m,
                "mass_arm_m": mass_arm_m,
                "stiffness_nm_per_rad": stiffness_nm_per_rad,
                "stiffness_eigenvalues": stiffness_eigenvalues,
                "stable": stable,
            }
        )
        if dynamically_stable is not UNSET:
            field_dict["dynamically_stable"] = dynamically_stable

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        static_margin = d.pop("static_margin")

        closed_form_static_margin = d.pop("closed_form_static_margin")

        cm_alpha_per_rad = d.pop("cm_alpha_per_rad")

        cl_alpha_per_rad = d.pop("cl_alpha_per_rad")

        neutral_point_x_m = d.pop("neutral_point_x_m")

        effective_pivot_x_m = d.pop("effective_pivot_x_m")

        lift_arm_m = d.pop("lift_arm_m")

        mass_arm_m = d.pop("mass_arm_m")

        stiffness_nm_per_rad = []
        _stiffness_nm_per_rad = d.pop("stiffness_nm_per_rad")
        for stiffness_nm_per_rad_item_data in _stiffness_nm_per_rad:
            stiffness_nm_per_rad_item = cast(list[float], stiffness_nm_per_rad_item_data)

            stiffness_nm_per_rad.append(stiffness_nm_per_rad_item)

        stiffness_eigenvalues = []
        _stiffness_eigenvalues = d.pop("stiffness_eigenvalues")
        for stiffness_eigenvalues_item_data in _stiffness_eigenvalues:
            stiffness_eigenvalues_item = cast(list[float], stiffness_eigenvalues_item_data)

            stiffness_eigenvalues.append(stiffness_eigenvalues_item)

        stable = d.pop("stable")

        def _parse_dynamically_stable(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        dynamically_stable = _parse_dynamically_stable(d.pop("dynamically_stable", UNSET))

        stability = cls(
            static_margin=static_margin,
            closed_form_static_margin=closed_form_static_margin,
            cm_alpha_per_rad=cm_alpha_per_rad,
            cl_alpha_per_rad=cl_alpha_per_rad,
            neutral_point_x_m=neutral_point_x_m,
            effective_pivot_x_m=effective_pivot_x_m,
            lift_arm_m=lift_arm_m,
            mass_arm_m=mass_arm_m,
            stiffness_nm_per_rad=stiffness_nm_per_rad,
            stiffness_eigenvalues=stiffness_eigenvalues,
            stable=stable,
            dynamically_stable=dynamically_stable,
        )

        stability.additional_properties = d
        return stability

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
