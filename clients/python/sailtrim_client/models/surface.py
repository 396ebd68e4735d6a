from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.spacing import Spacing
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.polar import Polar
    from ..models.section import Section


T = TypeVar("T", bound="Surface")


@_attrs_define
class Surface:
    """
    Attributes:
        name (str): Name of the surface (as in an AVL file).
        sections (list[Section]): Sections from one end of the surface to the other (at least 2), in order along the
            span.
        chordwise_panels (int): Vortex-lattice panels along the chord.
        spanwise_panels (int): Vortex-lattice strips across the whole surface, shared between its section intervals by
            span.
        chordwise_spacing (Spacing | Unset):
        spanwise_spacing (Spacing | Unset):
        mirror_y_m (float | None | Unset): Mirror a copy about y = value (AVL's YDUPLICATE).
        profile_polar (None | Polar | Unset):
    """

    name: str
    sections: list[Section]
    chordwise_panels: int
    spanwise_panels: int
    chordwise_spacing: Spacing | Unset = UNSET
    spanwise_spacing: Spacing | Unset = UNSET
    mirror_y_m: float | None | Unset = UNSET
    profile_polar: None | Polar | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.polar import Polar  # noqa: PLC0415

        name = self.name

        sections = []
        for sections_item_data in self.sections:
            sections_item = sections_item_data.to_dict()
            sections.append(sections_item)

        chordwise_panels = self.chordwise_panels

        spanwise_panels = self.spanwise_panels

        chordwise_spacing: str | Unset = UNSET
        if not isinstance(self.chordwise_spacing, Unset):
            chordwise_spacing = self.chordwise_spacing.value

        spanwise_spacing: str | Unset = UNSET
        if not isinstance(self.spanwise_spacing, Unset):
            spanwise_spacing = self.spanwise_spacing.value

        mirror_y_m: float | None | Unset
        if isinstance(self.mirror_y_m, Unset):
            mirror_y_m = UNSET
        else:
            mirror_y_m = self.mirror_y_m

        profile_polar: dict[str, Any] | None | Unset
        if isinstance(self.profile_polar, Unset):
            profile_polar = UNSET
        elif isinstance(self.profile_polar, Polar):
            profile_polar = self.profile_polar.to_dict()
        else:
            profile_polar = self.profile_polar

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
                "sections": sections,
                "chordwise_panels": chordwise_panels,
                "spanwise_panels": spanwise_panels,
            }
        )
        if chordwise_spacing is not UNSET:
            field_dict["chordwise_spacing"] = chordwise_spacing
        if spanwise_spacing is not UNSET:
            field_dict["spanwise_spacing"] = spanwise_spacing
        if mirror_y_m is not UNSET:
            field_dict["mirror_y_m"] = mirror_y_m
        if profile_polar is not UNSET:
            field_dict["profile_polar"] = profile_polar

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.polar import Polar  # noqa: PLC0415
        from ..models.section import Section  # noqa: PLC0415

        d = dict(src_dict)
        name = d.pop("name")

        sections = []
        _sections = d.pop("sections")
        for sections_item_data in _sections:
            sections_item = Section.from_dict(sections_item_data)

            sections.append(sections_item)

        chordwise_panels = d.pop("chordwise_panels")

        spanwise_panels = d.pop("spanwise_panels")

        _chordwise_spacing = d.pop("chordwise_spacing", UNSET)
        chordwise_spacing: Spacing | Unset
        if isinstance(_chordwise_spacing, Unset):
            chordwise_spacing = UNSET
        else:
            chordwise_spacing = Spacing(_chordwise_spacing)

        _spanwise_spacing = d.pop("spanwise_spacing", UNSET)
        spanwise_spacing: Spacing | Unset
        if isinstance(_spanwise_spacing, Unset):
            spanwise_spacing = UNSET
        else:
            spanwise_spacing = Spacing(_spanwise_spacing)

        def _parse_mirror_y_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        mirror_y_m = _parse_mirror_y_m(d.pop("mirror_y_m", UNSET))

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

        surface = cls(
            name=name,
            sections=sections,
            chordwise_panels=chordwise_panels,
            spanwise_panels=spanwise_panels,
            chordwise_spacing=chordwise_spacing,
            spanwise_spacing=spanwise_spacing,
            mirror_y_m=mirror_y_m,
            profile_polar=profile_polar,
        )

        return surface
