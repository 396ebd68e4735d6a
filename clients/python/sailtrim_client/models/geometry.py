from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.geometry_airfoils import GeometryAirfoils
    from ..models.parametric import Parametric
    from ..models.reference import Reference
    from ..models.surface import Surface


T = TypeVar("T", bound="Geometry")


@_attrs_define
class Geometry:
    """A sail or wing geometry: exactly one of `parametric`, `surfaces` (with
    `reference`) or `avl`.

    Geometry axes (AVL's): x aft along the chord, y spanwise, z normal, metres.

        Attributes:
            parametric (None | Parametric | Unset):
            surfaces (list[Surface] | None | Unset): Explicit lifting surfaces (with `reference`).
            reference (None | Reference | Unset):
            avl (None | str | Unset): The text of an AVL 3.x geometry file (AVL 3.52's format; what is approximated comes
                back in the response's `warnings`).
            airfoils (GeometryAirfoils | Unset): With `avl`: the text of each airfoil file its `AFILE` lines name (and each
                body file its `BFILE` lines name), keyed by the file name exactly as the line writes it (quotes removed), e.g.
                {"naca2412.dat": "NACA 2412\\n1.0 0.0013\\n…"}.
            avl_length_unit_m (float | None | Unset): With `avl`: metres per length unit of the AVL file (default 1; 0.0254
                for a file in inches, 0.3048 in feet). Every length of the file is multiplied by it (the reference area by its
                square); AVL's coefficients do not depend on it, the forces in newtons and the balance with the tether do. A
                sail outside 0.5–50 m of span or 0.1–500 m² of area is warned about.
    """

    parametric: None | Parametric | Unset = UNSET
    surfaces: list[Surface] | None | Unset = UNSET
    reference: None | Reference | Unset = UNSET
    avl: None | str | Unset = UNSET
    airfoils: GeometryAirfoils | Unset = UNSET
    avl_length_unit_m: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.parametric import Parametric  # noqa: PLC0415
        from ..models.reference import Reference  # noqa: PLC0415

        parametric: dict[str, Any] | None | Unset
        if isinstance(self.parametric, Unset):
            parametric = UNSET
        elif isinstance(self.parametric, Parametric):
            parametric = self.parametric.to_dict()
        else:
            parametric = self.parametric

        surfaces: list[dict[str, Any]] | None | Unset
        if isinstance(self.surfaces, Unset):
            surfaces = UNSET
        elif isinstance(self.surfaces, list):
            surfaces = []
            for surfaces_type_0_item_data in self.surfaces:
                surfaces_type_0_item = surfaces_type_0_item_data.to_dict()
                surfaces.append(surfaces_type_0_item)

        else:
            surfaces = self.surfaces

        reference: dict[str, Any] | None | Unset
        if isinstance(self.reference, Unset):
            reference = UNSET
        elif isinstance(self.reference, Reference):
            reference = self.reference.to_dict()
        else:
            reference = self.reference

        avl: None | str | Unset
        if isinstance(self.avl, Unset):
            avl = UNSET
        else:
            avl = self.avl

        airfoils: dict[str, Any] | Unset = UNSET
        if not isinstance(self.airfoils, Unset):
            airfoils = self.airfoils.to_dict()

        avl_length_unit_m: float | None | Unset
        if isinstance(self.avl_length_unit_m, Unset):
            avl_length_unit_m = UNSET
        else:
            avl_length_unit_m = self.avl_length_unit_m

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if parametric is not UNSET:
            field_dict["parametric"] = parametric
        if surfaces is not UNSET:
            field_dict["surfaces"] = surfaces
        if reference is not UNSET:
            field_dict["reference"] = reference
        if avl is not UNSET:
            field_dict["avl"] = avl
        if airfoils is not UNSET:
            field_dict["airfoils"] = airfoils
        if avl_length_unit_m is not UNSET:
            field_dict["avl_length_unit_m"] = avl_length_unit_m

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.geometry_airfoils import GeometryAirfoils  # noqa: PLC0415
        from ..models.parametric import Parametric  # noqa: PLC0415
        from ..models.reference import Reference  # noqa: PLC0415
        from ..models.surface import Surface  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_parametric(data: object) -> None | Parametric | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                parametric_type_0 = Parametric.from_dict(data)

                return parametric_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Parametric | Unset, data)

        parametric = _parse_parametric(d.pop("parametric", UNSET))

        def _parse_surfaces(data: object) -> list[Surface] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                surfaces_type_0 = []
                _surfaces_type_0 = data
                for surfaces_type_0_item_data in _surfaces_type_0:
                    surfaces_type_0_item = Surface.from_dict(surfaces_type_0_item_data)

                    surfaces_type_0.append(surfaces_type_0_item)

                return surfaces_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[Surface] | None | Unset, data)

        surfaces = _parse_surfaces(d.pop("surfaces", UNSET))

        def _parse_reference(data: object) -> None | Reference | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                reference_type_0 = Reference.from_dict(data)

                return reference_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Reference | Unset, data)

        reference = _parse_reference(d.pop("reference", UNSET))

        def _parse_avl(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        avl = _parse_avl(d.pop("avl", UNSET))

        _airfoils = d.pop("airfoils", UNSET)
        airfoils: GeometryAirfoils | Unset
        if isinstance(_airfoils, Unset):
            airfoils = UNSET
        else:
            airfoils = GeometryAirfoils.from_dict(_airfoils)

        def _parse_avl_length_unit_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        avl_length_unit_m = _parse_avl_length_unit_m(d.pop("avl_length_unit_m", UNSET))

        geometry = cls(
            parametric=parametric,
            surfaces=surfaces,
            reference=reference,
            avl=avl,
            airfoils=airfoils,
            avl_length_unit_m=avl_length_unit_m,
        )

        return geometry
