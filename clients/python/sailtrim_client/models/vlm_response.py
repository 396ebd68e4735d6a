from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.aero_derivatives import AeroDerivatives
    from ..models.coefficients import Coefficients
    from ..models.control_trim import ControlTrim
    from ..models.flow_condition import FlowCondition
    from ..models.strip import Strip
    from ..models.warning import Warning_


T = TypeVar("T", bound="VlmResponse")


@_attrs_define
class VlmResponse:
    """The VLM's answer.

    Attributes:
        condition (FlowCondition): Flow condition. Angles in degrees; rates normalised (p·b/2V, q·c/2V, r·b/2V,
            stability axes); control deflections by control name, degrees, positive by
            the right-hand rule about the hinge axis (trailing edge towards −z for a
            surface defined towards +y).
        coefficients (Coefficients): Coefficients on the wire (AVL's names and conventions).
        derivatives (AeroDerivatives): The lattice's exact stability and control derivatives at a condition
            (AVL's names and axes: coefficients as in [`Coefficients`], rates
            normalised in stability axes). Control derivatives are the extra
            properties `{coefficient}_{control}_per_deg`, per degree of the control.
        neutral_point_x_m (float): x of the neutral point, geometry axes, m.
        surfaces (list[str]): Surface names, in the order `strips` index them (a mirrored copy counts as its own
            surface).
        strips (list[Strip]): The span loading, one entry per strip.
        panels (int): Vortex-lattice panels.
        mach (float): Prandtl–Glauert Mach number of the solve.
        trailing_leg_forces (bool): Whether the loads include the trailing-leg forces (the request's
            `trailing_leg_forces`).
        span_efficiency (float | None | Unset): (CL² + CY²)/(π·AR·CDi) from the Trefftz plane; null without induced
            drag.
        trim (ControlTrim | None | Unset):
        warnings (list[Warning_] | Unset): What the input was accepted with but is approximated (e.g. an AVL BODY,
            modelled as AVL's slender body), in input order; empty when nothing is.
    """

    condition: FlowCondition
    coefficients: Coefficients
    derivatives: AeroDerivatives
    neutral_point_x_m: float
    surfaces: list[str]
    strips: list[Strip]
    panels: int
    mach: float
    trailing_leg_forces: bool
    span_efficiency: float | None | Unset = UNSET
    trim: ControlTrim | None | Unset = UNSET
    warnings: list[Warning_] | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.control_trim import ControlTrim  # noqa: PLC0415

        condition = self.condition.to_dict()

        coefficients = self.coefficients.to_dict()

        derivatives = self.derivatives.to_dict()

        neutral_point_x_m = self.neutral_point_x_m

        surfaces = self.surfaces

        strips = []
        for strips_item_data in self.strips:
            strips_item = strips_item_data.to_dict()
            strips.append(strips_item)

        panels = self.panels

        mach = self.mach

        trailing_leg_forces = self.trailing_leg_forces

        span_efficiency: float | None | Unset
        if isinstance(self.span_efficiency, Unset):
            span_efficiency = UNSET
        else:
            span_efficiency = self.span_efficiency

        trim: dict[str, Any] | None | Unset
        if isinstance(self.trim, Unset):
            trim = UNSET
        elif isinstance(self.trim, ControlTrim):
            trim = self.trim.to_dict()
        else:
            trim = self.trim

        warnings: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.warnings, Unset):
            warnings = []
            for warnings_item_data in self.warnings:
                warnings_item = warnings_item_data.to_dict()
                warnings.append(warnings_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "condition": condition,
                "coefficients": coefficients,
                "derivatives": derivatives,
                "neutral_point_x_m": neutral_point_x_m,
                "surfaces": surfaces,
                "strips": strips,
                "panels": panels,
                "mach": mach,
                "trailing_leg_forces": trailing_leg_forces,
            }
        )
        if span_efficiency is not UNSET:
            field_dict["span_efficiency"] = span_efficiency
        if trim is not UNSET:
            field_dict["trim"] = trim
        if warnings is not UNSET:
            field_dict["warnings"] = warnings

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.aero_derivatives import AeroDerivatives  # noqa: PLC0415
        from ..models.coefficients import Coefficients  # noqa: PLC0415
        from ..models.control_trim import ControlTrim  # noqa: PLC0415
        from ..models.flow_condition import FlowCondition  # noqa: PLC0415
        from ..models.strip import Strip  # noqa: PLC0415
        from ..models.warning import Warning_  # noqa: PLC0415

        d = dict(src_dict)
        condition = FlowCondition.from_dict(d.pop("condition"))

        coefficients = Coefficients.from_dict(d.pop("coefficients"))

        derivatives = AeroDerivatives.from_dict(d.pop("derivatives"))

        neutral_point_x_m = d.pop("neutral_point_x_m")

        surfaces = cast(list[str], d.pop("surfaces"))

        strips = []
        _strips = d.pop("strips")
        for strips_item_data in _strips:
            strips_item = Strip.from_dict(strips_item_data)

            strips.append(strips_item)

        panels = d.pop("panels")

        mach = d.pop("mach")

        trailing_leg_forces = d.pop("trailing_leg_forces")

        def _parse_span_efficiency(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        span_efficiency = _parse_span_efficiency(d.pop("span_efficiency", UNSET))

        def _parse_trim(data: object) -> ControlTrim | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                trim_type_0 = ControlTrim.from_dict(data)

                return trim_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ControlTrim | None | Unset, data)

        trim = _parse_trim(d.pop("trim", UNSET))

        _warnings = d.pop("warnings", UNSET)
        warnings: list[Warning_] | Unset = UNSET
        if _warnings is not UNSET:
            warnings = []
            for warnings_item_data in _warnings:
                warnings_item = Warning_.from_dict(warnings_item_data)

                warnings.append(warnings_item)

        vlm_response = cls(
            condition=condition,
            coefficients=coefficients,
            derivatives=derivatives,
            neutral_point_x_m=neutral_point_x_m,
            surfaces=surfaces,
            strips=strips,
            panels=panels,
            mach=mach,
            trailing_leg_forces=trailing_leg_forces,
            span_efficiency=span_efficiency,
            trim=trim,
            warnings=warnings,
        )

        vlm_response.additional_properties = d
        return vlm_response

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
