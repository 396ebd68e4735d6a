from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.flow_condition_controls_deg import FlowConditionControlsDeg


T = TypeVar("T", bound="FlowCondition")


@_attrs_define
class FlowCondition:
    """Flow condition. Angles in degrees; rates normalised (p·b/2V, q·c/2V, r·b/2V,
    stability axes); control deflections by control name, degrees, positive by
    the right-hand rule about the hinge axis (trailing edge towards −z for a
    surface defined towards +y).

        Attributes:
            alpha_deg (float | Unset): Angle of attack, geometry axes (AVL's convention), degrees; |α| < 90.
            beta_deg (float | Unset): Sideslip, degrees; |β| < 90.
            roll_rate (float | Unset): Stability-axis roll rate p̂ = p·b/2V; |p̂| < 1.
            pitch_rate (float | Unset): Pitch rate q̂ = q·c/2V; |q̂| < 1.
            yaw_rate (float | Unset): Stability-axis yaw rate r̂ = r·b/2V; |r̂| < 1.
            controls_deg (FlowConditionControlsDeg | Unset): Control deflections by control name, degrees, within ±45
                (positive by the right-hand rule about the hinge axis).
            mach (float | None | Unset): Freestream Mach number for the Prandtl–Glauert correction; default 0,
                or the Mach of an AVL file's header.
    """

    alpha_deg: float | Unset = UNSET
    beta_deg: float | Unset = UNSET
    roll_rate: float | Unset = UNSET
    pitch_rate: float | Unset = UNSET
    yaw_rate: float | Unset = UNSET
    controls_deg: FlowConditionControlsDeg | Unset = UNSET
    mach: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        alpha_deg = self.alpha_deg

        beta_deg = self.beta_deg

        roll_rate = self.roll_rate

        pitch_rate = self.pitch_rate

        yaw_rate = self.yaw_rate

        controls_deg: dict[str, Any] | Unset = UNSET
        if not isinstance(self.controls_deg, Unset):
            controls_deg = self.controls_deg.to_dict()

        mach: float | None | Unset
        if isinstance(self.mach, Unset):
            mach = UNSET
        else:
            mach = self.mach

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if alpha_deg is not UNSET:
            field_dict["alpha_deg"] = alpha_deg
        if beta_deg is not UNSET:
            field_dict["beta_deg"] = beta_deg
        if roll_rate is not UNSET:
            field_dict["roll_rate"] = roll_rate
        if pitch_rate is not UNSET:
            field_dict["pitch_rate"] = pitch_rate
        if yaw_rate is not UNSET:
            field_dict["yaw_rate"] = yaw_rate
        if controls_deg is not UNSET:
            field_dict["controls_deg"] = controls_deg
        if mach is not UNSET:
            field_dict["mach"] = mach

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.flow_condition_controls_deg import FlowConditionControlsDeg  # noqa: PLC0415

        d = dict(src_dict)
        alpha_deg = d.pop("alpha_deg", UNSET)

        beta_deg = d.pop("beta_deg", UNSET)

        roll_rate = d.pop("roll_rate", UNSET)

        pitch_rate = d.pop("pitch_rate", UNSET)

        yaw_rate = d.pop("yaw_rate", UNSET)

        _controls_deg = d.pop("controls_deg", UNSET)
        controls_deg: FlowConditionControlsDeg | Unset
        if isinstance(_controls_deg, Unset):
            controls_deg = UNSET
        else:
            controls_deg = FlowConditionControlsDeg.from_dict(_controls_deg)

        def _parse_mach(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        mach = _parse_mach(d.pop("mach", UNSET))

        flow_condition = cls(
            alpha_deg=alpha_deg,
            beta_deg=beta_deg,
            roll_rate=roll_rate,
            pitch_rate=pitch_rate,
            yaw_rate=yaw_rate,
            controls_deg=controls_deg,
            mach=mach,
        )

        return flow_condition
