from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.derivative_axes import DerivativeAxes
from ..types import UNSET, Unset

T = TypeVar("T", bound="Derivatives")


@_attrs_define
class Derivatives:
    """Thesis eqs 4.19–4.26 with the elevator drag even in δe, plus the terms a
    one-sided sail has (CY0, CY_alpha, CL_beta). CL is normal to the flow in
    the x–z plane and CY along +y; CD and Cl, Cn are in the `axes` chosen
    (default stability, AVL's and the thesis's); signs as AVL's (Cl > 0 right
    wing down, Cm > 0 nose up, Cn > 0 nose right); moments about
    `moment_reference_m` (default the centre of mass); derivatives per radian
    of α, β and δe.

        Attributes:
            reference_area_m2 (float): Reference area S of the coefficients, m².
            reference_chord_m (float): Reference chord c (of Cm), m.
            reference_span_m (float): Reference span b (of Cl and Cn), m.
            CL_alpha_per_rad (float): dCL/dα, per rad (> 0).
            cm_alpha_per_rad (float): dCm/dα, per rad.
            axes (DerivativeAxes | Unset): The axes of a derivative table's drag and of its roll and yaw moments.
            moment_reference_m (list[float] | None | Unset): Point the moments are about, geometry axes (as
                `sail.center_of_mass_m`), m; absent: the centre of mass.
            cl0 (float | Unset): Lift coefficient at α = δe = 0.
            CL_beta_per_rad (float | Unset): dCL/dβ, per rad.
            CL_elevator_per_rad (float | Unset): dCL/dδe, per rad.
            cd0 (float | Unset): Drag coefficient at zero lift.
            k (float | Unset): Induced-drag factor: CD ∋ k·CL².
            cd_elevator_2_per_rad_2 (float | Unset): Elevator drag: CD ∋ CD_elevator2·δe², per rad².
            cy0 (float | Unset): Side-force coefficient at α = β = δe = 0.
            cy_alpha_per_rad (float | Unset): dCY/dα, per rad.
            cy_beta_per_rad (float | Unset): dCY/dβ, per rad.
            cy_elevator_per_rad (float | Unset): dCY/dδe, per rad.
            cl_0 (float | Unset): Rolling-moment coefficient at α = β = δe = 0.
            Cl_alpha_per_rad (float | Unset): dCl/dα, per rad.
            Cl_beta_per_rad (float | Unset): dCl/dβ, per rad.
            Cl_elevator_per_rad (float | Unset): dCl/dδe, per rad.
            cm_0 (float | Unset): Pitching-moment coefficient at α = β = δe = 0.
            cm_beta_per_rad (float | Unset): dCm/dβ, per rad.
            cm_elevator_per_rad (float | Unset): dCm/dδe, per rad.
            cn_0 (float | Unset): Yawing-moment coefficient at α = β = δe = 0.
            cn_alpha_per_rad (float | Unset): dCn/dα, per rad.
            cn_beta_per_rad (float | Unset): dCn/dβ, per rad.
            cn_elevator_per_rad (float | Unset): dCn/dδe, per rad.
    """

    reference_area_m2: float
    reference_chord_m: float
    reference_span_m: float
    CL_alpha_per_rad: float
    cm_alpha_per_rad: float
    axes: DerivativeAxes | Unset = UNSET
    moment_reference_m: list[float] | None | Unset = UNSET
    cl0: float | Unset = UNSET
    CL_beta_per_rad: float | Unset = UNSET
    CL_elevator_per_rad: float | Unset = UNSET
    cd0: float | Unset = UNSET
    k: float | Unset = UNSET
    cd_elevator_2_per_rad_2: float | Unset = UNSET
    cy0: float | Unset = UNSET
    cy_alpha_per_rad: float | Unset = UNSET
    cy_beta_per_rad: float | Unset = UNSET
    cy_elevator_per_rad: float | Unset = UNSET
    cl_0: float | Unset = UNSET
    Cl_alpha_per_rad: float | Unset = UNSET
    Cl_beta_per_rad: float | Unset = UNSET
    Cl_elevator_per_rad: float | Unset = UNSET
    cm_0: float | Unset = UNSET
    cm_beta_per_rad: float | Unset = UNSET
    cm_elevator_per_rad: float | Unset = UNSET
    cn_0: float | Unset = UNSET
    cn_alpha_per_rad: float | Unset = UNSET
    cn_beta_per_rad: float | Unset = UNSET
    cn_elevator_per_rad: float | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        reference_area_m2 = self.reference_area_m2

        reference_chord_m = self.reference_chord_m

        reference_span_m = self.reference_span_m

        CL_alpha_per_rad = self.CL_alpha_per_rad

        cm_alpha_per_rad = self.cm_alpha_per_rad

        axes: str | Unset = UNSET
        if not isinstance(self.axes, Unset):
            axes = self.axes.value

        moment_reference_m: list[float] | None | Unset
        if isinstance(self.moment_reference_m, Unset):
            moment_reference_m = UNSET
        elif isinstance(self.moment_reference_m, list):
            moment_reference_m = self.moment_reference_m

        else:
            moment_reference_m = self.moment_reference_m

        cl0 = self.cl0

        CL_beta_per_rad = self.CL_beta_per_rad

        CL_elevator_per_rad = self.CL_elevator_per_rad

        cd0 = self.cd0

        k = self.k

        cd_elevator_2_per_rad_2 = self.cd_elevator_2_per_rad_2

        cy0 = self.cy0

        cy_alpha_per_rad = self.cy_alpha_per_rad

        cy_beta_per_rad = self.cy_beta_per_rad

        cy_elevator_per_rad = self.cy_elevator_per_rad

        cl_0 = self.cl_0

        Cl_alpha_per_rad = self.Cl_alpha_per_rad

        Cl_beta_per_rad = self.Cl_beta_per_rad

        Cl_elevator_per_rad = self.Cl_elevator_per_rad

        cm_0 = self.cm_0

        cm_beta_per_rad = self.cm_beta_per_rad

        cm_elevator_per_rad = self.cm_elevator_per_rad

        cn_0 = self.cn_0

        cn_alpha_per_rad = self.cn_alpha_per_rad

        cn_beta_per_rad = self.cn_beta_per_rad

        cn_elevator_per_rad = self.cn_elevator_per_rad

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "reference_area_m2": reference_area_m2,
                "reference_chord_m": reference_chord_m,
                "reference_span_m": reference_span_m,
                "CL_alpha_per_rad": CL_alpha_per_rad,
                "Cm_alpha_per_rad": cm_alpha_per_rad,
            }
        )
        if axes is not UNSET:
            field_dict["axes"] = axes
        if moment_reference_m is not UNSET:
            field_dict["moment_reference_m"] = moment_reference_m
        if cl0 is not UNSET:
            field_dict["CL0"] = cl0
        if CL_beta_per_rad is not UNSET:
            field_dict["CL_beta_per_rad"] = CL_beta_per_rad
        if CL_elevator_per_rad is not UNSET:
            field_dict["CL_elevator_per_rad"] = CL_elevator_per_rad
        if cd0 is not UNSET:
            field_dict["CD0"] = cd0
        if k is not UNSET:
            field_dict["k"] = k
        if cd_elevator_2_per_rad_2 is not UNSET:
            field_dict["CD_elevator2_per_rad2"] = cd_elevator_2_per_rad_2
        if cy0 is not UNSET:
            field_dict["CY0"] = cy0
        if cy_alpha_per_rad is not UNSET:
            field_dict["CY_alpha_per_rad"] = cy_alpha_per_rad
        if cy_beta_per_rad is not UNSET:
            field_dict["CY_beta_per_rad"] = cy_beta_per_rad
        if cy_elevator_per_rad is not UNSET:
            field_dict["CY_elevator_per_rad"] = cy_elevator_per_rad
        if cl_0 is not UNSET:
            field_dict["Cl0"] = cl_0
        if Cl_alpha_per_rad is not UNSET:
            field_dict["Cl_alpha_per_rad"] = Cl_alpha_per_rad
        if Cl_beta_per_rad is not UNSET:
            field_dict["Cl_beta_per_rad"] = Cl_beta_per_rad
        if Cl_elevator_per_rad is not UNSET:
            field_dict["Cl_elevator_per_rad"] = Cl_elevator_per_rad
        if cm_0 is not UNSET:
            field_dict["Cm0"] = cm_0
        if cm_beta_per_rad is not UNSET:
            field_dict["Cm_beta_per_rad"] = cm_beta_per_rad
        if cm_elevator_per_rad is not UNSET:
            field_dict["Cm_elevator_per_rad"] = cm_elevator_per_rad
        if cn_0 is not UNSET:
            field_dict["Cn0"] = cn_0
        if cn_alpha_per_rad is not UNSET:
            field_dict["Cn_alpha_per_rad"] = cn_alpha_per_rad
        if cn_beta_per_rad is not UNSET:
            field_dict["Cn_beta_per_rad"] = cn_beta_per_rad
        if cn_elevator_per_rad is not UNSET:
            field_dict["Cn_elevator_per_rad"] = cn_elevator_per_rad

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        reference_area_m2 = d.pop("reference_area_m2")

        reference_chord_m = d.pop("reference_chord_m")

        reference_span_m = d.pop("reference_span_m")

        CL_alpha_per_rad = d.pop("CL_alpha_per_rad")

        cm_alpha_per_rad = d.pop("Cm_alpha_per_rad")

        _axes = d.pop("axes", UNSET)
        axes: DerivativeAxes | Unset
        if isinstance(_axes, Unset):
            axes = UNSET
        else:
            axes = DerivativeAxes(_axes)

        def _parse_moment_reference_m(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                moment_reference_m_type_0 = cast(list[float], data)

                return moment_reference_m_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        moment_reference_m = _parse_moment_reference_m(d.pop("moment_reference_m", UNSET))

        cl0 = d.pop("CL0", UNSET)

        CL_beta_per_rad = d.pop("CL_beta_per_rad", UNSET)

        CL_elevator_per_rad = d.pop("CL_elevator_per_rad", UNSET)

        cd0 = d.pop("CD0", UNSET)

        k = d.pop("k", UNSET)

        cd_elevator_2_per_rad_2 = d.pop("CD_elevator2_per_rad2", UNSET)

        cy0 = d.pop("CY0", UNSET)

        cy_alpha_per_rad = d.pop("CY_alpha_per_rad", UNSET)

        cy_beta_per_rad = d.pop("CY_beta_per_rad", UNSET)

        cy_elevator_per_rad = d.pop("CY_elevator_per_rad", UNSET)

        cl_0 = d.pop("Cl0", UNSET)

        Cl_alpha_per_rad = d.pop("Cl_alpha_per_rad", UNSET)

        Cl_beta_per_rad = d.pop("Cl_beta_per_rad", UNSET)

        Cl_elevator_per_rad = d.pop("Cl_elevator_per_rad", UNSET)

        cm_0 = d.pop("Cm0", UNSET)

        cm_beta_per_rad = d.pop("Cm_beta_per_rad", UNSET)

        cm_elevator_per_rad = d.pop("Cm_elevator_per_rad", UNSET)

        cn_0 = d.pop("Cn0", UNSET)

        cn_alpha_per_rad = d.pop("Cn_alpha_per_rad", UNSET)

        cn_beta_per_rad = d.pop("Cn_beta_per_rad", UNSET)

        cn_elevator_per_rad = d.pop("Cn_elevator_per_rad", UNSET)

        derivatives = cls(
            reference_area_m2=reference_area_m2,
            reference_chord_m=reference_chord_m,
            reference_span_m=reference_span_m,
            CL_alpha_per_rad=CL_alpha_per_rad,
            cm_alpha_per_rad=cm_alpha_per_rad,
            axes=axes,
            moment_reference_m=moment_reference_m,
            cl0=cl0,
            CL_beta_per_rad=CL_beta_per_rad,
            CL_elevator_per_rad=CL_elevator_per_rad,
            cd0=cd0,
            k=k,
            cd_elevator_2_per_rad_2=cd_elevator_2_per_rad_2,
            cy0=cy0,
            cy_alpha_per_rad=cy_alpha_per_rad,
            cy_beta_per_rad=cy_beta_per_rad,
            cy_elevator_per_rad=cy_elevator_per_rad,
            cl_0=cl_0,
            Cl_alpha_per_rad=Cl_alpha_per_rad,
            Cl_beta_per_rad=Cl_beta_per_rad,
            Cl_elevator_per_rad=Cl_elevator_per_rad,
            cm_0=cm_0,
            cm_beta_per_rad=cm_beta_per_rad,
            cm_elevator_per_rad=cm_elevator_per_rad,
            cn_0=cn_0,
            cn_alpha_per_rad=cn_alpha_per_rad,
            cn_beta_per_rad=cn_beta_per_rad,
            cn_elevator_per_rad=cn_elevator_per_rad,
        )

        return derivatives
