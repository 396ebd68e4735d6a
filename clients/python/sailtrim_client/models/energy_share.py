from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="EnergyShare")


@_attrs_define
class EnergyShare:
    """One mode's share of the kinetic energy in one kind of motion.

    Attributes:
        motion (str): `balloon_along_wind`, `balloon_across_wind`, `balloon_vertical`, `sail_along_wind`,
            `sail_across_wind`, `sail_vertical` (CM translation), `sail_rotation_chord_x`, `sail_rotation_span_y`,
            `sail_rotation_normal_z`.
        share (float): Fraction of the mode's kinetic energy, 0–1.
    """

    motion: str
    share: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        motion = self.motion

        share = self.share

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "motion": motion,
                "share": share,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        motion = d.pop("motion")

        share = d.pop("share")

        energy_share = cls(
            motion=motion,
            share=share,
        )

        energy_share.additional_properties = d
        return energy_share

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
