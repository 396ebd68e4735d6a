from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.dynamics_reason import DynamicsReason
from ..types import UNSET, Unset

T = TypeVar("T", bound="DynamicsDiagnostics")


@_attrs_define
class DynamicsDiagnostics:
    """What the service knows of why a design has no dynamics.

    Attributes:
        reason (DynamicsReason): Why a design has no dynamic model about its trim (the equilibrium
            stands; no input of the request is wrong as such).
        input_ (None | str | Unset): The JSON pointer of the input the failure concerns, when one does (e.g. the inertia
            for a singular tensor, the tether for its cable law).
        residual_mps2 (float | None | Unset): The residual acceleration of the equations at the trim, m/s²
            (`not_an_equilibrium`).
        time_s (float | None | Unset): When a simulated motion left the model, s from its start
            (`left_model_coordinates`).
    """

    reason: DynamicsReason
    input_: None | str | Unset = UNSET
    residual_mps2: float | None | Unset = UNSET
    time_s: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        reason = self.reason.value

        input_: None | str | Unset
        if isinstance(self.input_, Unset):
            input_ = UNSET
        else:
            input_ = self.input_

        residual_mps2: float | None | Unset
        if isinstance(self.residual_mps2, Unset):
            residual_mps2 = UNSET
        else:
            residual_mps2 = self.residual_mps2

        time_s: float | None | Unset
        if isinstance(self.time_s, Unset):
            time_s = UNSET
        else:
            time_s = self.time_s

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "reason": reason,
            }
        )
        if input_ is not UNSET:
            field_dict["input"] = input_
        if residual_mps2 is not UNSET:
            field_dict["residual_mps2"] = residual_mps2
        if time_s is not UNSET:
            field_dict["time_s"] = time_s

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        reason = DynamicsReason(d.pop("reason"))

        def _parse_input_(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        input_ = _parse_input_(d.pop("input", UNSET))

        def _parse_residual_mps2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        residual_mps2 = _parse_residual_mps2(d.pop("residual_mps2", UNSET))

        def _parse_time_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        time_s = _parse_time_s(d.pop("time_s", UNSET))

        dynamics_diagnostics = cls(
            reason=reason,
            input_=input_,
            residual_mps2=residual_mps2,
            time_s=time_s,
        )

        dynamics_diagnostics.additional_properties = d
        return dynamics_diagnostics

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
