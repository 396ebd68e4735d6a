from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.control_mode import ControlMode
from ..models.control_variable import ControlVariable
from ..types import UNSET, Unset

T = TypeVar("T", bound="Control")


@_attrs_define
class Control:
    """The operating point the equilibrium holds.

    Attributes:
        mode (ControlMode): The operating point.
        value (float | None | Unset): The setting: degrees for `alpha` and `elevator`, the lift coefficient for `cl`;
            absent for `max_cross_wind_drift`.
        variable (ControlVariable | None | Unset):
    """

    mode: ControlMode
    value: float | None | Unset = UNSET
    variable: ControlVariable | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        mode = self.mode.value

        value: float | None | Unset
        if isinstance(self.value, Unset):
            value = UNSET
        else:
            value = self.value

        variable: None | str | Unset
        if isinstance(self.variable, Unset):
            variable = UNSET
        elif isinstance(self.variable, ControlVariable):
            variable = self.variable.value
        else:
            variable = self.variable

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "mode": mode,
            }
        )
        if value is not UNSET:
            field_dict["value"] = value
        if variable is not UNSET:
            field_dict["variable"] = variable

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        mode = ControlMode(d.pop("mode"))

        def _parse_value(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        value = _parse_value(d.pop("value", UNSET))

        def _parse_variable(data: object) -> ControlVariable | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                variable_type_0 = ControlVariable(data)

                return variable_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ControlVariable | None | Unset, data)

        variable = _parse_variable(d.pop("variable", UNSET))

        control = cls(
            mode=mode,
            value=value,
            variable=variable,
        )

        return control
