from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.section_control import SectionControl


T = TypeVar("T", bound="Section")


@_attrs_define
class Section:
    """
    Attributes:
        leading_edge_m (list[float]): Leading-edge point, geometry axes [x aft, y span, z normal], m.
        chord_m (float): Chord, m (> 0).
        twist_deg (float | Unset): Incidence about the spanwise axis, degrees, positive leading edge up (AVL's Ainc).
        naca (None | str | Unset): NACA 4-digit designation of the camber line; absent: flat plate.
        controls (list[SectionControl] | Unset): Control surfaces hinged at this section (AVL's CONTROL lines),
            interpolated to the next section with the same control.
    """

    leading_edge_m: list[float]
    chord_m: float
    twist_deg: float | Unset = UNSET
    naca: None | str | Unset = UNSET
    controls: list[SectionControl] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        leading_edge_m = self.leading_edge_m

        chord_m = self.chord_m

        twist_deg = self.twist_deg

        naca: None | str | Unset
        if isinstance(self.naca, Unset):
            naca = UNSET
        else:
            naca = self.naca

        controls: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.controls, Unset):
            controls = []
            for controls_item_data in self.controls:
                controls_item = controls_item_data.to_dict()
                controls.append(controls_item)

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "leading_edge_m": leading_edge_m,
                "chord_m": chord_m,
            }
        )
        if twist_deg is not UNSET:
            field_dict["twist_deg"] = twist_deg
        if naca is not UNSET:
            field_dict["naca"] = naca
        if controls is not UNSET:
            field_dict["controls"] = controls

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.section_control import SectionControl  # noqa: PLC0415

        d = dict(src_dict)
        leading_edge_m = cast(list[float], d.pop("leading_edge_m"))

        chord_m = d.pop("chord_m")

        twist_deg = d.pop("twist_deg", UNSET)

        def _parse_naca(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        naca = _parse_naca(d.pop("naca", UNSET))

        _controls = d.pop("controls", UNSET)
        controls: list[SectionControl] | Unset = UNSET
        if _controls is not UNSET:
            controls = []
            for controls_item_data in _controls:
                controls_item = SectionControl.from_dict(controls_item_data)

                controls.append(controls_item)

        section = cls(
            leading_edge_m=leading_edge_m,
            chord_m=chord_m,
            twist_deg=twist_deg,
            naca=naca,
            controls=controls,
        )

        return section
