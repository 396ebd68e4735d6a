from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="GridAxis")


@_attrs_define
class GridAxis:
    """One axis of the grid.

    Attributes:
        pointer (str): JSON pointer into the request, e.g. `/control/value` or `/sail/mass_kg`.
        values (list[Any]): The values the axis takes, in order.
    """

    pointer: str
    values: list[Any]

    def to_dict(self) -> dict[str, Any]:
        pointer = self.pointer

        values = self.values

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pointer": pointer,
                "values": values,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        pointer = d.pop("pointer")

        values = cast(list[Any], d.pop("values"))

        grid_axis = cls(
            pointer=pointer,
            values=values,
        )

        return grid_axis
