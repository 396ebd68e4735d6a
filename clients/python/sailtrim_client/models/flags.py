from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="Flags")


@_attrs_define
class Flags:
    """Feasibility flags.

    Attributes:
        stall (bool): |CL| above the sail's `cl_max`.
        section_stall (bool): A strip's |cl| above `section_cl_max` (either sign).
        elevator_saturated (bool): |δe| beyond `elevator_limit_deg`.
        outside_wind_table (bool): An altitude outside the wind table (the wind there was held).
        slack_tether (bool): Always false in an answer: a slack tether is no equilibrium (kept for compatibility).
    """

    stall: bool
    section_stall: bool
    elevator_saturated: bool
    outside_wind_table: bool
    slack_tether: bool
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        stall = self.stall

        section_stall = self.section_stall

        elevator_saturated = self.elevator_saturated

        outside_wind_table = self.outside_wind_table

        slack_tether = self.slack_tether

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "stall": stall,
                "section_stall": section_stall,
                "elevator_saturated": elevator_saturated,
                "outside_wind_table": outside_wind_table,
                "slack_tether": slack_tether,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        stall = d.pop("stall")

        section_stall = d.pop("section_stall")

        elevator_saturated = d.pop("elevator_saturated")

        outside_wind_table = d.pop("outside_wind_table")

        slack_tether = d.pop("slack_tether")

        flags = cls(
            stall=stall,
            section_stall=section_stall,
            elevator_saturated=elevator_saturated,
            outside_wind_table=outside_wind_table,
            slack_tether=slack_tether,
        )

        flags.additional_properties = d
        return flags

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
