from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="GeometryAirfoils")


@_attrs_define
class GeometryAirfoils:
    """With `avl`: the text of each airfoil file its `AFILE` lines name (and each body file its `BFILE` lines name), keyed
    by the file name exactly as the line writes it (quotes removed), e.g. {"naca2412.dat": "NACA 2412\\n1.0
    0.0013\\n…"}.

    """

    additional_properties: dict[str, str] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        geometry_airfoils = cls()

        geometry_airfoils.additional_properties = d
        return geometry_airfoils

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> str:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: str) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
