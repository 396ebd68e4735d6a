from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="SectionControl")


@_attrs_define
class SectionControl:
    """
    Attributes:
        name (str): Control name; sections sharing a name form one control.
        hinge_chord_fraction (float): Hinge position as a fraction of the chord from the leading edge (AVL's Xhinge), in
            (0, 1).
        gain (float | Unset): Deflection of this surface per unit control deflection (default 1).
        hinge_axis (list[float] | None | Unset): Hinge axis direction, geometry axes (absent: along the hinge line
            between the sections).
        duplicate_sign (float | Unset): Sign of the deflection on the mirrored copy (AVL's SgnDup, default 1).
    """

    name: str
    hinge_chord_fraction: float
    gain: float | Unset = UNSET
    hinge_axis: list[float] | None | Unset = UNSET
    duplicate_sign: float | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        hinge_chord_fraction = self.hinge_chord_fraction

        gain = self.gain

        hinge_axis: list[float] | None | Unset
        if isinstance(self.hinge_axis, Unset):
            hinge_axis = UNSET
        elif isinstance(self.hinge_axis, list):
            hinge_axis = self.hinge_axis

        else:
            hinge_axis = self.hinge_axis

        duplicate_sign = self.duplicate_sign

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
                "hinge_chord_fraction": hinge_chord_fraction,
            }
        )
        if gain is not UNSET:
            field_dict["gain"] = gain
        if hinge_axis is not UNSET:
            field_dict["hinge_axis"] = hinge_axis
        if duplicate_sign is not UNSET:
            field_dict["duplicate_sign"] = duplicate_sign

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        name = d.pop("name")

        hinge_chord_fraction = d.pop("hinge_chord_fraction")

        gain = d.pop("gain", UNSET)

        def _parse_hinge_axis(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                hinge_axis_type_0 = cast(list[float], data)

                return hinge_axis_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        hinge_axis = _parse_hinge_axis(d.pop("hinge_axis", UNSET))

        duplicate_sign = d.pop("duplicate_sign", UNSET)

        section_control = cls(
            name=name,
            hinge_chord_fraction=hinge_chord_fraction,
            gain=gain,
            hinge_axis=hinge_axis,
            duplicate_sign=duplicate_sign,
        )

        return section_control
