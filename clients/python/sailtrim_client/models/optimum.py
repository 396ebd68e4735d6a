from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.binding_constraint import BindingConstraint
from ..models.control_variable import ControlVariable

T = TypeVar("T", bound="Optimum")


@_attrs_define
class Optimum:
    """The control setting that maximizes the cross-wind drift.

    Attributes:
        variable (ControlVariable): The control that `max_cross_wind_drift` searches over.
        value (float): The best setting: CL, or degrees for `alpha` and `elevator`.
        binding_constraint (BindingConstraint): What stops the drift growing at the best setting.
        solves (int): Equilibrium solves the search spent.
    """

    variable: ControlVariable
    value: float
    binding_constraint: BindingConstraint
    solves: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        variable = self.variable.value

        value = self.value

        binding_constraint = self.binding_constraint.value

        solves = self.solves

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "variable": variable,
                "value": value,
                "binding_constraint": binding_constraint,
                "solves": solves,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        variable = ControlVariable(d.pop("variable"))

        value = d.pop("value")

        binding_constraint = BindingConstraint(d.pop("binding_constraint"))

        solves = d.pop("solves")

        optimum = cls(
            variable=variable,
            value=value,
            binding_constraint=binding_constraint,
            solves=solves,
        )

        optimum.additional_properties = d
        return optimum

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
