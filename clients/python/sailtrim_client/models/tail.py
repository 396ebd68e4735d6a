from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.polar import Polar


T = TypeVar("T", bound="Tail")


@_attrs_define
class Tail:
    """
    Attributes:
        span_m (float): Tail span, m.
        chord_m (float): Tail chord, m (untapered).
        arm_m (float): Wing-root leading edge to tail leading edge, along x, m.
        spanwise_center_m (float | None | Unset): Spanwise centre of the tail, m from the wing root; default mid-span.
        normal_offset_m (float | Unset): Offset of the tail plane along z, m.
        elevator_chord_fraction (float | Unset): Elevator chord as a fraction of the tail chord, hinged ahead of the
            trailing edge (default 0.35); its control is named "elevator".
        naca (None | str | Unset): NACA 4-digit designation of the tail's camber line; absent: flat plate.
        profile_polar (None | Polar | Unset):
        chordwise_panels (int | Unset): Vortex-lattice panels along the tail chord (default 8).
        spanwise_panels (int | Unset): Vortex-lattice strips along the tail span (default 16).
    """

    span_m: float
    chord_m: float
    arm_m: float
    spanwise_center_m: float | None | Unset = UNSET
    normal_offset_m: float | Unset = UNSET
    elevator_chord_fraction: float | Unset = UNSET
    naca: None | str | Unset = UNSET
    profile_polar: None | Polar | Unset = UNSET
    chordwise_panels: int | Unset = UNSET
    spanwise_panels: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.polar import Polar  # noqa: PLC0415

        span_m = self.span_m

        chord_m = self.chord_m

        arm_m = self.arm_m

        spanwise_center_m: float | None | Unset
        if isinstance(self.spanwise_center_m, Unset):
            spanwise_center_m = UNSET
        else:
            spanwise_center_m = self.spanwise_center_m

        normal_offset_m = self.normal_offset_m

        elevator_chord_fraction = self.elevator_chord_fraction

        naca: None | str | Unset
        if isinstance(self.naca, Unset):
            naca = UNSET
        else:
            naca = self.naca

        profile_polar: dict[str, Any] | None | Unset
        if isinstance(self.profile_polar, Unset):
            profile_polar = UNSET
        elif isinstance(self.profile_polar, Polar):
            profile_polar = self.profile_polar.to_dict()
        else:
            profile_polar = self.profile_polar

        chordwise_panels = self.chordwise_panels

        spanwise_panels = self.spanwise_panels

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "span_m": span_m,
                "chord_m": chord_m,
                "arm_m": arm_m,
            }
        )
        if spanwise_center_m is not UNSET:
            field_dict["spanwise_center_m"] = spanwise_center_m
        if normal_offset_m is not UNSET:
            field_dict["normal_offset_m"] = normal_offset_m
        if elevator_chord_fraction is not UNSET:
            field_dict["elevator_chord_fraction"] = elevator_chord_fraction
        if naca is not UNSET:
            field_dict["naca"] = naca
        if profile_polar is not UNSET:
            field_dict["profile_polar"] = profile_polar
        if chordwise_panels is not UNSET:
            field_dict["chordwise_panels"] = chordwise_panels
        if spanwise_panels is not UNSET:
            field_dict["spanwise_panels"] = spanwise_panels

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.polar import Polar  # noqa: PLC0415

        d = dict(src_dict)
        span_m = d.pop("span_m")

        chord_m = d.pop("chord_m")

        arm_m = d.pop("arm_m")

        def _parse_spanwise_center_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        spanwise_center_m = _parse_spanwise_center_m(d.pop("spanwise_center_m", UNSET))

        normal_offset_m = d.pop("normal_offset_m", UNSET)

        elevator_chord_fraction = d.pop("elevator_chord_fraction", UNSET)

        def _parse_naca(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        naca = _parse_naca(d.pop("naca", UNSET))

        def _parse_profile_polar(data: object) -> None | Polar | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                profile_polar_type_0 = Polar.from_dict(data)

                return profile_polar_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Polar | Unset, data)

        profile_polar = _parse_profile_polar(d.pop("profile_polar", UNSET))

        chordwise_panels = d.pop("chordwise_panels", UNSET)

        spanwise_panels = d.pop("spanwise_panels", UNSET)

        tail = cls(
            span_m=span_m,
            chord_m=chord_m,
            arm_m=arm_m,
            spanwise_center_m=spanwise_center_m,
            normal_offset_m=normal_offset_m,
            elevator_chord_fraction=elevator_chord_fraction,
            naca=naca,
            profile_polar=profile_polar,
            chordwise_panels=chordwise_panels,
            spanwise_panels=spanwise_panels,
        )

        return tail
