from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.polar import Polar


T = TypeVar("T", bound="Wing")


@_attrs_define
class Wing:
    """
    Attributes:
        span_m (float): Span from the root (y = 0, the tether end) to the tip, m.
        root_chord_m (float): Chord at the root, m.
        tip_chord_m (float): Chord at the tip, m (linear taper between).
        quarter_chord_sweep_deg (float | Unset): Sweep of the quarter-chord line, degrees, positive tip aft.
        naca (None | str | Unset): NACA 4-digit designation of the camber line ("4412"); absent: flat plate.
        tip_twist_deg (float | Unset): Tip incidence relative to the root, degrees.
        profile_polar (None | Polar | Unset):
        chordwise_panels (int | Unset): Vortex-lattice panels along the chord (default 12; cosine spacing).
        spanwise_panels (int | Unset): Vortex-lattice strips along the span (default 40; cosine spacing).
    """

    span_m: float
    root_chord_m: float
    tip_chord_m: float
    quarter_chord_sweep_deg: float | Unset = UNSET
    naca: None | str | Unset = UNSET
    tip_twist_deg: float | Unset = UNSET
    profile_polar: None | Polar | Unset = UNSET
    chordwise_panels: int | Unset = UNSET
    spanwise_panels: int | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.polar import Polar  # noqa: PLC0415

        span_m = self.span_m

        root_chord_m = self.root_chord_m

        tip_chord_m = self.tip_chord_m

        quarter_chord_sweep_deg = self.quarter_chord_sweep_deg

        naca: None | str | Unset
        if isinstance(self.naca, Unset):
            naca = UNSET
        else:
            naca = self.naca

        tip_twist_deg = self.tip_twist_deg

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
                "root_chord_m": root_chord_m,
                "tip_chord_m": tip_chord_m,
            }
        )
        if quarter_chord_sweep_deg is not UNSET:
            field_dict["quarter_chord_sweep_deg"] = quarter_chord_sweep_deg
        if naca is not UNSET:
            field_dict["naca"] = naca
        if tip_twist_deg is not UNSET:
            field_dict["tip_twist_deg"] = tip_twist_deg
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

        root_chord_m = d.pop("root_chord_m")

        tip_chord_m = d.pop("tip_chord_m")

        quarter_chord_sweep_deg = d.pop("quarter_chord_sweep_deg", UNSET)

        def _parse_naca(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        naca = _parse_naca(d.pop("naca", UNSET))

        tip_twist_deg = d.pop("tip_twist_deg", UNSET)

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

        wing = cls(
            span_m=span_m,
            root_chord_m=root_chord_m,
            tip_chord_m=tip_chord_m,
            quarter_chord_sweep_deg=quarter_chord_sweep_deg,
            naca=naca,
            tip_twist_deg=tip_twist_deg,
            profile_polar=profile_polar,
            chordwise_panels=chordwise_panels,
            spanwise_panels=spanwise_panels,
        )

        return wing
