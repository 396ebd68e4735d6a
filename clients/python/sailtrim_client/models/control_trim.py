from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ControlTrim")


@_attrs_define
class ControlTrim:
    """Control trimmed to Cm = 0.

    Attributes:
        control (str): The control trimmed.
        deflection_deg (float): Its deflection for Cm = 0 about the reference point, degrees.
        cl (float): Lift coefficient at the trim.
        cd (float): Drag coefficient at the trim.
    """

    control: str
    deflection_deg: float
    cl: float
    cd: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        control = self.control

        deflection_deg = self.deflection_deg

        cl = self.cl

        cd = self.cd

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "control": control,
                "deflection_deg": deflection_deg,
                "CL": cl,
                "CD": cd,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        control = d.pop("control")

        deflection_deg = d.pop("deflection_deg")

        cl = d.pop("CL")

        cd = d.pop("CD")

        control_trim = cls(
            control=control,
            deflection_deg=deflection_deg,
            cl=cl,
            cd=cd,
        )

        control_trim.additional_properties = d
        return control_trim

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
