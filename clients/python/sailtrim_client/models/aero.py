from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.aero_derivatives import AeroDerivatives
    from ..models.coefficients import Coefficients
    from ..models.strip import Strip


T = TypeVar("T", bound="Aero")


@_attrs_define
class Aero:
    """The aerodynamics at the trim.

    Attributes:
        coefficients (Coefficients): Coefficients on the wire (AVL's names and conventions).
        max_section_cl (float): Largest section cl (VLM) or CL (derivative model).
        min_section_cl (float): Smallest (most negative) section cl (VLM) or CL (derivative model).
        reference_area_m2 (float): The area the coefficients refer to, m².
        strips (list[Strip]): The span loading at the trim, one entry per strip (empty for the derivative model).
        derivatives (AeroDerivatives | None | Unset):
        span_efficiency (float | None | Unset): (CL² + CY²)/(π·AR·CDi) from the Trefftz plane; null for the derivative
            model or without induced drag.
    """

    coefficients: Coefficients
    max_section_cl: float
    min_section_cl: float
    reference_area_m2: float
    strips: list[Strip]
    derivatives: AeroDerivatives | None | Unset = UNSET
    span_efficiency: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.aero_derivatives import AeroDerivatives  # noqa: PLC0415

        coefficients = self.coefficients.to_dict()

        max_section_cl = self.max_section_cl

        min_section_cl = self.min_section_cl

        reference_area_m2 = self.reference_area_m2

        strips = []
        for strips_item_data in self.strips:
            strips_item = strips_item_data.to_dict()
            strips.append(strips_item)

        derivatives: dict[str, Any] | None | Unset
        if isinstance(self.derivatives, Unset):
            derivatives = UNSET
        elif isinstance(self.derivatives, AeroDerivatives):
            derivatives = self.derivatives.to_dict()
        else:
            derivatives = self.derivatives

        span_efficiency: float | None | Unset
        if isinstance(self.span_efficiency, Unset):
            span_efficiency = UNSET
        else:
            span_efficiency = self.span_efficiency

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "coefficients": coefficients,
                "max_section_cl": max_section_cl,
                "min_section_cl": min_section_cl,
                "reference_area_m2": reference_area_m2,
                "strips": strips,
            }
        )
        if derivatives is not UNSET:
            field_dict["derivatives"] = derivatives
        if span_efficiency is not UNSET:
            field_dict["span_efficiency"] = span_efficiency

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.aero_derivatives import AeroDerivatives  # noqa: PLC0415
        from ..models.coefficients import Coefficients  # noqa: PLC0415
        from ..models.strip import Strip  # noqa: PLC0415

        d = dict(src_dict)
        coefficients = Coefficients.from_dict(d.pop("coefficients"))

        max_section_cl = d.pop("max_section_cl")

        min_section_cl = d.pop("min_section_cl")

        reference_area_m2 = d.pop("reference_area_m2")

        strips = []
        _strips = d.pop("strips")
        for strips_item_data in _strips:
            strips_item = Strip.from_dict(strips_item_data)

            strips.append(strips_item)

        def _parse_derivatives(data: object) -> AeroDerivatives | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                derivatives_type_0 = AeroDerivatives.from_dict(data)

                return derivatives_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AeroDerivatives | None | Unset, data)

        derivatives = _parse_derivatives(d.pop("derivatives", UNSET))

        def _parse_span_efficiency(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        span_efficiency = _parse_span_efficiency(d.pop("span_efficiency", UNSET))

        aero = cls(
            coefficients=coefficients,
            max_section_cl=max_section_cl,
            min_section_cl=min_section_cl,
            reference_area_m2=reference_area_m2,
            strips=strips,
            derivatives=derivatives,
            span_efficiency=span_efficiency,
        )

        aero.additional_properties = d
        return aero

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
