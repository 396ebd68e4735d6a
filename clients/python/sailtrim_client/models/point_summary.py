from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.binding_constraint import BindingConstraint
from ..types import UNSET, Unset

T = TypeVar("T", bound="PointSummary")


@_attrs_define
class PointSummary:
    """The headline numbers of one point (the CSV's columns).

    Attributes:
        alpha_deg (float): Lattice angle of attack at the trim, degrees (`trim.alpha_deg`).
        elevator_deg (float): Elevator deflection at the trim, degrees (`trim.elevator_deg`).
        cl (float): Lift coefficient at the trim (`trim.CL`).
        cd (float): Drag coefficient at the trim (`trim.CD`).
        theta_x_deg (float): Roll of the span out of the vertical, degrees (`trim.theta_x_deg`).
        cross_wind_force_n (float): Tether pull on the balloon across the wind, N (`guidance.cross_wind_force_n`).
        tether_tension_n (float): Tether tension at the balloon, N (`guidance.tether_tension_n`).
        cross_wind_drift_mps (float): Balloon velocity relative to its air across the wind, m/s
            (`drift.cross_wind_mps`).
        along_wind_drift_mps (float): Balloon velocity relative to its air along the wind, m/s (`drift.along_wind_mps`).
        static_margin (float): Full-model static margin, reference chords (`stability.static_margin`).
        closed_form_static_margin (float): Tether-corrected closed-form static margin
            (`stability.closed_form_static_margin`).
        stable (bool): Statically stable in all three axes (`stability.stable`).
        mass_arm_m (float): Spanwise distance from the tether point to the centre of mass, m.
        lift_arm_m (float): Spanwise distance from the tether point to the centre of lift, m.
        sail_altitude_m (float): Geometric altitude of the sail's centre of mass, m.
        balloon_altitude_m (float): Geometric altitude of the balloon, m.
        dynamic_pressure_pa (float): Dynamic pressure at the sail, Pa.
        airspeed_mps (float): Sail speed relative to its air, m/s.
        max_section_cl (float): Largest section cl (VLM) or CL (derivative model).
        reference_area_m2 (float): The area the coefficients refer to, m².
        stall (bool): |CL| above `cl_max`.
        section_stall (bool): A strip's |cl| above `section_cl_max`.
        elevator_saturated (bool): |δe| beyond the elevator limit.
        outside_wind_table (bool): An altitude outside the wind table.
        iterations (int): Newton iterations of the final solve.
        binding_constraint (BindingConstraint | None | Unset):
        dynamically_stable (bool | None | Unset): With dynamics: every non-neutral mode decays
            (`stability.dynamically_stable`).
        least_damped_mode (None | str | Unset): With dynamics: the name of the least-damped mode.
        least_damping_ratio (float | None | Unset): With dynamics: the least-damped mode's damping ratio −σ/|λ|
            (negative when it grows).
        least_damped_real_per_s (float | None | Unset): With dynamics: the least-damped mode's σ, 1/s.
        least_damped_imaginary_per_s (float | None | Unset): With dynamics: the least-damped mode's ω, rad/s.
        least_damped_period_s (float | None | Unset): With dynamics: the least-damped mode's period, s (absent for a
            real mode).
        least_damped_time_to_half_s (float | None | Unset): With dynamics: the least-damped mode's time to half
            amplitude, s (absent when it grows).
        least_damped_time_to_double_s (float | None | Unset): With dynamics: the least-damped mode's time to double
            amplitude, s (absent when it decays).
    """

    alpha_deg: float
    elevator_deg: float
    cl: float
    cd: float
    theta_x_deg: float
    cross_wind_force_n: float
    tether_tension_n: float
    cross_wind_drift_mps: float
    along_wind_drift_mps: float
    static_margin: float
    closed_form_static_margin: float
    stable: bool
    mass_arm_m: float
    lift_arm_m: float
    sail_altitude_m: float
    balloon_altitude_m: float
    dynamic_pressure_pa: float
    airspeed_mps: float
    max_section_cl: float
    reference_area_m2: float
    stall: bool
    section_stall: bool
    elevator_saturated: bool
    outside_wind_table: bool
    iterations: int
    binding_constraint: BindingConstraint | None | Unset = UNSET
    dynamically_stable: bool | None | Unset = UNSET
    least_damped_mode: None | str | Unset = UNSET
    least_damping_ratio: float | None | Unset = UNSET
    least_damped_real_per_s: float | None | Unset = UNSET
    least_damped_imaginary_per_s: float | None | Unset = UNSET
    least_damped_period_s: float | None | Unset = UNSET
    least_damped_time_to_half_s: float | None | Unset = UNSET
    least_damped_time_to_double_s: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        alpha_deg = self.alpha_deg

        elevator_deg = self.elevator_deg

        cl = self.cl

        cd = self.cd

        theta_x_deg = self.theta_x_deg

        cross_wind_force_n = self.cross_wind_force_n

        tether_tension_n = self.tether_tension_n

        cross_wind_drift_mps = self.cross_wind_drift_mps

        along_wind_drift_mps = self.along_wind_drift_mps

        static_margin = self.static_margin

        closed_form_static_margin = self.closed_form_static_margin

        stable = self.stable

        mass_arm_m = self.mass_arm_m

        lift_arm_m = self.lift_arm_m

        sail_altitude_m = self.sail_altitude_m

        balloon_altitude_m = self.balloon_altitude_m

        dynamic_pressure_pa = self.dynamic_pressure_pa

        airspeed_mps = self.airspeed_mps

        max_section_cl = self.max_section_cl

        reference_area_m2 = self.reference_area_m2

        stall = self.stall

        section_stall = self.section_stall

        elevator_saturated = self.elevator_saturated

        outside_wind_table = self.outside_wind_table

        iterations = self.iterations

        binding_constraint: None | str | Unset
        if isinstance(self.binding_constraint, Unset):
            binding_constraint = UNSET
        elif isinstance(self.binding_constraint, BindingConstraint):
            binding_constraint = self.binding_constraint.value
        else:
            binding_constraint = self.binding_constraint

        dynamically_stable: bool | None | Unset
        if isinstance(self.dynamically_stable, Unset):
            dynamically_stable = UNSET
        else:
            dynamically_stable = self.dynamically_stable

        least_damped_mode: None | str | Unset
        if isinstance(self.least_damped_mode, Unset):
            least_damped_mode = UNSET
        else:
            least_damped_mode = self.least_damped_mode

        least_damping_ratio: float | None | Unset
        if isinstance(self.least_damping_ratio, Unset):
            least_damping_ratio = UNSET
        else:
            least_damping_ratio = self.least_damping_ratio

        least_damped_real_per_s: float | None | Unset
        if isinstance(self.least_damped_real_per_s, Unset):
            least_damped_real_per_s = UNSET
        else:
            least_damped_real_per_s = self.least_damped_real_per_s

        least_damped_imaginary_per_s: float | None | Unset
        if isinstance(self.least_damped_imaginary_per_s, Unset):
            least_damped_imaginary_per_s = UNSET
        else:
            least_damped_imaginary_per_s = self.least_damped_imaginary_per_s

        least_damped_period_s: float | None | Unset
        if isinstance(self.least_damped_period_s, Unset):
            least_damped_period_s = UNSET
        else:
            least_damped_period_s = self.least_damped_period_s

        least_damped_time_to_half_s: float | None | Unset
        if isinstance(self.least_damped_time_to_half_s, Unset):
            least_damped_time_to_half_s = UNSET
        else:
            least_damped_time_to_half_s = self.least_damped_time_to_half_s

        least_damped_time_to_double_s: float | None | Unset
        if isinstance(self.least_damped_time_to_double_s, Unset):
            least_damped_time_to_double_s = UNSET
        else:
            least_damped_time_to_double_s = self.least_damped_time_to_double_s

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "alpha_deg": alpha_deg,
                "elevator_deg": elevator_deg,
                "CL": cl,
                "CD": cd,
                "theta_x_deg": theta_x_deg,
                "cross_wind_force_n": cross_wind_force_n,
                "tether_tension_n": tether_tension_n,
                "cross_wind_drift_mps": cross_wind_drift_mps,
                "along_wind_drift_mps": along_wind_drift_mps,
                "static_margin": static_margin,
                "closed_form_static_margin": closed_form_static_margin,
                "stable": stable,
                "mass_arm_m": mass_arm_m,
                "lift_arm_m": lift_arm_m,
                "sail_altitude_m": sail_altitude_m,
                "balloon_altitude_m": balloon_altitude_m,
                "dynamic_pressure_pa": dynamic_pressure_pa,
                "airspeed_mps": airspeed_mps,
                "max_section_cl": max_section_cl,
                "reference_area_m2": reference_area_m2,
                "stall": stall,
                "section_stall": section_stall,
                "elevator_saturated": elevator_saturated,
                "outside_wind_table": outside_wind_table,
                "iterations": iterations,
            }
        )
        if binding_constraint is not UNSET:
            field_dict["binding_constraint"] = binding_constraint
        if dynamically_stable is not UNSET:
            field_dict["dynamically_stable"] = dynamically_stable
        if least_damped_mode is not UNSET:
            field_dict["least_damped_mode"] = least_damped_mode
        if least_damping_ratio is not UNSET:
            field_dict["least_damping_ratio"] = least_damping_ratio
        if least_damped_real_per_s is not UNSET:
            field_dict["least_damped_real_per_s"] = least_damped_real_per_s
        if least_damped_imaginary_per_s is not UNSET:
            field_dict["least_damped_imaginary_per_s"] = least_damped_imaginary_per_s
        if least_damped_period_s is not UNSET:
            field_dict["least_damped_period_s"] = least_damped_period_s
        if least_damped_time_to_half_s is not UNSET:
            field_dict["least_damped_time_to_half_s"] = least_damped_time_to_half_s
        if least_damped_time_to_double_s is not UNSET:
            field_dict["least_damped_time_to_double_s"] = least_damped_time_to_double_s

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        alpha_deg = d.pop("alpha_deg")

        elevator_deg = d.pop("elevator_deg")

        cl = d.pop("CL")

        cd = d.pop("CD")

        theta_x_deg = d.pop("theta_x_deg")

        cross_wind_force_n = d.pop("cross_wind_force_n")

        tether_tension_n = d.pop("tether_tension_n")

        cross_wind_drift_mps = d.pop("cross_wind_drift_mps")

        along_wind_drift_mps = d.pop("along_wind_drift_mps")

        static_margin = d.pop("static_margin")

        closed_form_static_margin = d.pop("closed_form_static_margin")

        stable = d.pop("stable")

        mass_arm_m = d.pop("mass_arm_m")

        lift_arm_m = d.pop("lift_arm_m")

        sail_altitude_m = d.pop("sail_altitude_m")

        balloon_altitude_m = d.pop("balloon_altitude_m")

        dynamic_pressure_pa = d.pop("dynamic_pressure_pa")

        airspeed_mps = d.pop("airspeed_mps")

        max_section_cl = d.pop("max_section_cl")

        reference_area_m2 = d.pop("reference_area_m2")

        stall = d.pop("stall")

        section_stall = d.pop("section_stall")

        elevator_saturated = d.pop("elevator_saturated")

        outside_wind_table = d.pop("outside_wind_table")

        iterations = d.pop("iterations")

        def _parse_binding_constraint(data: object) -> BindingConstraint | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                binding_constraint_type_0 = BindingConstraint(data)

                return binding_constraint_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BindingConstraint | None | Unset, data)

        binding_constraint = _parse_binding_constraint(d.pop("binding_constraint", UNSET))

        def _parse_dynamically_stable(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        dynamically_stable = _parse_dynamically_stable(d.pop("dynamically_stable", UNSET))

        def _parse_least_damped_mode(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        least_damped_mode = _parse_least_damped_mode(d.pop("least_damped_mode", UNSET))

        def _parse_least_damping_ratio(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        least_damping_ratio = _parse_least_damping_ratio(d.pop("least_damping_ratio", UNSET))

        def _parse_least_damped_real_per_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        least_damped_real_per_s = _parse_least_damped_real_per_s(d.pop("least_damped_real_per_s", UNSET))

        def _parse_least_damped_imaginary_per_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        least_damped_imaginary_per_s = _parse_least_damped_imaginary_per_s(d.pop("least_damped_imaginary_per_s", UNSET))

        def _parse_least_damped_period_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        least_damped_period_s = _parse_least_damped_period_s(d.pop("least_damped_period_s", UNSET))

        def _parse_least_damped_time_to_half_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        least_damped_time_to_half_s = _parse_least_damped_time_to_half_s(d.pop("least_damped_time_to_half_s", UNSET))

        def _parse_least_damped_time_to_double_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        least_damped_time_to_double_s = _parse_least_damped_time_to_double_s(
            d.pop("least_damped_time_to_double_s", UNSET)
        )

        point_summary = cls(
            alpha_deg=alpha_deg,
            elevator_deg=elevator_deg,
            cl=cl,
            cd=cd,
            theta_x_deg=theta_x_deg,
            cross_wind_force_n=cross_wind_force_n,
            tether_tension_n=tether_tension_n,
            cross_wind_drift_mps=cross_wind_drift_mps,
            along_wind_drift_mps=along_wind_drift_mps,
            static_margin=static_margin,
            closed_form_static_margin=closed_form_static_margin,
            stable=stable,
            mass_arm_m=mass_arm_m,
            lift_arm_m=lift_arm_m,
            sail_altitude_m=sail_altitude_m,
            balloon_altitude_m=balloon_altitude_m,
            dynamic_pressure_pa=dynamic_pressure_pa,
            airspeed_mps=airspeed_mps,
            max_section_cl=max_section_cl,
            reference_area_m2=reference_area_m2,
            stall=stall,
            section_stall=section_stall,
            elevator_saturated=elevator_saturated,
            outside_wind_table=outside_wind_table,
            iterations=iterations,
            binding_constraint=binding_constraint,
            dynamically_stable=dynamically_stable,
            least_damped_mode=least_damped_mode,
            least_damping_ratio=least_damping_ratio,
            least_damped_real_per_s=least_damped_real_per_s,
            least_damped_imaginary_per_s=least_damped_imaginary_per_s,
            least_damped_period_s=least_damped_period_s,
            least_damped_time_to_half_s=least_damped_time_to_half_s,
            least_damped_time_to_double_s=least_damped_time_to_double_s,
        )

        point_summary.additional_properties = d
        return point_summary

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
