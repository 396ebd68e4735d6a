from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.geometry import Geometry
    from ..models.inertia_tensor import InertiaTensor
    from ..models.sail_controls_deg import SailControlsDeg


T = TypeVar("T", bound="Sail")


@_attrs_define
class Sail:
    """The sail: mass properties, attachment, geometry and limits.

    Attributes:
        mass_kg (float): Sail mass (structure and ballast), kg; > 0.
        center_of_mass_m (list[float]): Centre of mass, geometry axes [x aft, y from the root to the tip, z normal], m.
        tether_point_m (list[float]): Tether attachment point, geometry axes [x aft, y from the root to the tip, z
            normal], m.
        geometry (Geometry | None | Unset):
        cl_max (float | Unset): Sail lift coefficient above which it is flagged as stalled (default 1.0).
        section_cl_max (float | Unset): Section lift coefficient, either sign, above which a strip is flagged as stalled
            (default 1.2).
        elevator_limit_deg (float | Unset): Largest elevator deflection either way, degrees, in (0, 45] (default 20).
        elevator_control (str | Unset): Name of the geometry's control that trims the sail (default "elevator").
        controls_deg (SailControlsDeg | Unset): Fixed deflections of the geometry's other controls, by name, degrees,
            within ±45.
        inertia_kg_m2 (InertiaTensor | None | Unset):
        mass_avl (None | str | Unset): For the dynamics: the text of an AVL `.mass` file, whose total mass and centre of
            mass must match `mass_kg` and `center_of_mass_m` (within 0.1 % and 1 mm). Not with `inertia_kg_m2`.
    """

    mass_kg: float
    center_of_mass_m: list[float]
    tether_point_m: list[float]
    geometry: Geometry | None | Unset = UNSET
    cl_max: float | Unset = UNSET
    section_cl_max: float | Unset = UNSET
    elevator_limit_deg: float | Unset = UNSET
    elevator_control: str | Unset = UNSET
    controls_deg: SailControlsDeg | Unset = UNSET
    inertia_kg_m2: InertiaTensor | None | Unset = UNSET
    mass_avl: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.geometry import Geometry  # noqa: PLC0415
        from ..models.inertia_tensor import InertiaTensor  # noqa: PLC0415

        mass_kg = self.mass_kg

        center_of_mass_m = self.center_of_mass_m

        tether_point_m = self.tether_point_m

        geometry: dict[str, Any] | None | Unset
        if isinstance(self.geometry, Unset):
            geometry = UNSET
        elif isinstance(self.geometry, Geometry):
            geometry = self.geometry.to_dict()
        else:
            geometry = self.geometry

        cl_max = self.cl_max

        section_cl_max = self.section_cl_max

        elevator_limit_deg = self.elevator_limit_deg

        elevator_control = self.elevator_control

        controls_deg: dict[str, Any] | Unset = UNSET
        if not isinstance(self.controls_deg, Unset):
            controls_deg = self.controls_deg.to_dict()

        inertia_kg_m2: dict[str, Any] | None | Unset
        if isinstance(self.inertia_kg_m2, Unset):
            inertia_kg_m2 = UNSET
        elif isinstance(self.inertia_kg_m2, InertiaTensor):
            inertia_kg_m2 = self.inertia_kg_m2.to_dict()
        else:
            inertia_kg_m2 = self.inertia_kg_m2

        mass_avl: None | str | Unset
        if isinstance(self.mass_avl, Unset):
            mass_avl = UNSET
        else:
            mass_avl = self.mass_avl

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "mass_kg": mass_kg,
                "center_of_mass_m": center_of_mass_m,
                "tether_point_m": tether_point_m,
            }
        )
        if geometry is not UNSET:
            field_dict["geometry"] = geometry
        if cl_max is not UNSET:
            field_dict["cl_max"] = cl_max
        if section_cl_max is not UNSET:
            field_dict["section_cl_max"] = section_cl_max
        if elevator_limit_deg is not UNSET:
            field_dict["elevator_limit_deg"] = elevator_limit_deg
        if elevator_control is not UNSET:
            field_dict["elevator_control"] = elevator_control
        if controls_deg is not UNSET:
            field_dict["controls_deg"] = controls_deg
        if inertia_kg_m2 is not UNSET:
            field_dict["inertia_kg_m2"] = inertia_kg_m2
        if mass_avl is not UNSET:
            field_dict["mass_avl"] = mass_avl

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.geometry import Geometry  # noqa: PLC0415
        from ..models.inertia_tensor import InertiaTensor  # noqa: PLC0415
        from ..models.sail_controls_deg import SailControlsDeg  # noqa: PLC0415

        d = dict(src_dict)
        mass_kg = d.pop("mass_kg")

        center_of_mass_m = cast(list[float], d.pop("center_of_mass_m"))

        tether_point_m = cast(list[float], d.pop("tether_point_m"))

        def _parse_geometry(data: object) -> Geometry | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                geometry_type_0 = Geometry.from_dict(data)

                return geometry_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Geometry | None | Unset, data)

        geometry = _parse_geometry(d.pop("geometry", UNSET))

        cl_max = d.pop("cl_max", UNSET)

        section_cl_max = d.pop("section_cl_max", UNSET)

        elevator_limit_deg = d.pop("elevator_limit_deg", UNSET)

        elevator_control = d.pop("elevator_control", UNSET)

        _controls_deg = d.pop("controls_deg", UNSET)
        controls_deg: SailControlsDeg | Unset
        if isinstance(_controls_deg, Unset):
            controls_deg = UNSET
        else:
            controls_deg = SailControlsDeg.from_dict(_controls_deg)

        def _parse_inertia_kg_m2(data: object) -> InertiaTensor | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                inertia_kg_m2_type_0 = InertiaTensor.from_dict(data)

                return inertia_kg_m2_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(InertiaTensor | None | Unset, data)

        inertia_kg_m2 = _parse_inertia_kg_m2(d.pop("inertia_kg_m2", UNSET))

        def _parse_mass_avl(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        mass_avl = _parse_mass_avl(d.pop("mass_avl", UNSET))

        sail = cls(
            mass_kg=mass_kg,
            center_of_mass_m=center_of_mass_m,
            tether_point_m=tether_point_m,
            geometry=geometry,
            cl_max=cl_max,
            section_cl_max=section_cl_max,
            elevator_limit_deg=elevator_limit_deg,
            elevator_control=elevator_control,
            controls_deg=controls_deg,
            inertia_kg_m2=inertia_kg_m2,
            mass_avl=mass_avl,
        )

        return sail
