from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Polar")


@_attrs_define
class Polar:
    """Profile drag polar `cd = cd0 + cd2·cl²`.

    Attributes:
        cd0 (float): Profile drag coefficient at zero section lift.
        cd2 (float | Unset): Profile drag growth with the square of the section lift coefficient (default 0).
    """

    cd0: float
    cd2: float | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        cd0 = self.cd0

        cd2 = self.cd2

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "cd0": cd0,
            }
        )
        if cd2 is not UNSET:
            field_dict["cd2"] = cd2

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        cd0 = d.pop("cd0")

        cd2 = d.pop("cd2", UNSET)

        polar = cls(
            cd0=cd0,
            cd2=cd2,
        )

        return polar
