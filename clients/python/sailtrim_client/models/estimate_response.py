from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.binding_limit import BindingLimit
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.closed_form_stability import ClosedFormStability
    from ..models.closed_trim import ClosedTrim


T = TypeVar("T", bound="EstimateResponse")


@_attrs_define
class EstimateResponse:
    """Closed-form estimate of a design candidate.

    Attributes:
        sail_weight_n (float): Sail weight at its altitude, N.
        sail_altitude_m (float): Geometric altitude of the sail's centre of mass, m.
        balloon_altitude_m (float): Geometric altitude of the balloon (at its float altitude, no drift), m.
        dynamic_pressure_pa (float): q at the sail from the full wind difference, Pa.
        span_ratio (float): y_cm / y_l: spanwise arms of the centre of mass and of lift from the tether point.
        maximum (ClosedTrim): The 2-D trim at one lift.
        binding_limit (BindingLimit): Which limit sets the maximum guidance.
        unconstrained_lift_n (float): The lift the maximum would need without the CL_max cap, N.
        unconstrained_cl (float): The CL the maximum would need without the CL_max cap.
        stability (ClosedFormStability): Static stability with the tether (corrected eq 3.23).
        at_requested_cl (ClosedTrim | None | Unset):
        at_requested_cl_error (None | str | Unset): Why the requested CL has no 2-D trim (slack tether, no moment
            equilibrium).
    """

    sail_weight_n: float
    sail_altitude_m: float
    balloon_altitude_m: float
    dynamic_pressure_pa: float
    span_ratio: float
    maximum: ClosedTrim
    binding_limit: BindingLimit
    unconstrained_lift_n: float
    unconstrained_cl: float
    stability: ClosedFormStability
    at_requested_cl: ClosedTrim | None | Unset = UNSET
    at_requested_cl_error: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.closed_trim import ClosedTrim  # noqa: PLC0415

        sail_weight_n = self.sail_weight_n

        sail_altitude_m = self.sail_altitude_m

        balloon_altitude_m = self.balloon_altitude_m

        dynamic_pressure_pa = self.dynamic_pressure_pa

        span_ratio = self.span_ratio

        maximum = self.maximum.to_dict()

        binding_limit = self.binding_limit.value

        unconstrained_lift_n = self.unconstrained_lift_n

        unconstrained_cl = self.unconstrained_cl

        stability = self.stability.to_dict()

        at_requested_cl: dict[str, Any] | None | Unset
        if isinstance(self.at_requested_cl, Unset):
            at_requested_cl = UNSET
        elif isinstance(self.at_requested_cl, ClosedTrim):
            at_requested_cl = self.at_requested_cl.to_dict()
        else:
            at_requested_cl = self.at_requested_cl

        at_requested_cl_error: None | str | Unset
        if isinstance(self.at_requested_cl_error, Unset):
            at_requested_cl_error = UNSET
        else:
            at_requested_cl_error = self.at_requested_cl_error

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "sail_weight_n": sail_weight_n,
                "sail_altitude_m": sail_altitude_m,
                "balloon_altitude_m": balloon_altitude_m,
                "dynamic_pressure_pa": dynamic_pressure_pa,
                "span_ratio": span_ratio,
                "maximum": maximum,
                "binding_limit": binding_limit,
                "unconstrained_lift_n": unconstrained_lift_n,
                "unconstrained_cl": unconstrained_cl,
                "stability": stability,
            }
        )
        if at_requested_cl is not UNSET:
            field_dict["at_requested_cl"] = at_requested_cl
        if at_requested_cl_error is not UNSET:
            field_dict["at_requested_cl_error"] = at_requested_cl_error

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.closed_form_stability import ClosedFormStability  # noqa: PLC0415
        from ..models.closed_trim import ClosedTrim  # noqa: PLC0415

        d = dict(src_dict)
        sail_weight_n = d.pop("sail_weight_n")

        sail_altitude_m = d.pop("sail_altitude_m")

        balloon_altitude_m = d.pop("balloon_altitude_m")

        dynamic_pressure_pa = d.pop("dynamic_pressure_pa")

        span_ratio = d.pop("span_ratio")

        maximum = ClosedTrim.from_dict(d.pop("maximum"))

        binding_limit = BindingLimit(d.pop("binding_limit"))

        unconstrained_lift_n = d.pop("unconstrained_lift_n")

        unconstrained_cl = d.pop("unconstrained_cl")

        stability = ClosedFormStability.from_dict(d.pop("stability"))

        def _parse_at_requested_cl(data: object) -> ClosedTrim | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                at_requested_cl_type_0 = ClosedTrim.from_dict(data)

                return at_requested_cl_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ClosedTrim | None | Unset, data)

        at_requested_cl = _parse_at_requested_cl(d.pop("at_requested_cl", UNSET))

        def _parse_at_requested_cl_error(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        at_requested_cl_error = _parse_at_requested_cl_error(d.pop("at_requested_cl_error", UNSET))

        estimate_response = cls(
            sail_weight_n=sail_weight_n,
            sail_altitude_m=sail_altitude_m,
            balloon_altitude_m=balloon_altitude_m,
            dynamic_pressure_pa=dynamic_pressure_pa,
            span_ratio=span_ratio,
            maximum=maximum,
            binding_limit=binding_limit,
            unconstrained_lift_n=unconstrained_lift_n,
            unconstrained_cl=unconstrained_cl,
            stability=stability,
            at_requested_cl=at_requested_cl,
            at_requested_cl_error=at_requested_cl_error,
        )

        estimate_response.additional_properties = d
        return estimate_response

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
