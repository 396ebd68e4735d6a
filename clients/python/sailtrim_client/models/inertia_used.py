from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.inertia_source_name import InertiaSourceName

if TYPE_CHECKING:
    from ..models.inertia_tensor import InertiaTensor


T = TypeVar("T", bound="InertiaUsed")


@_attrs_define
class InertiaUsed:
    """The mass properties the dynamics used.

    Attributes:
        mass_kg (float): Sail mass, kg.
        center_of_mass_m (list[float]): Centre of mass, geometry axes [x aft, y root to tip, z normal], m.
        inertia_kg_m2 (InertiaTensor): The sail's inertia tensor about its centre of mass, geometry axes (x aft,
            y from the root to the tip, z normal), kg·m². Products of inertia in AVL's
            convention: `ixy = ∫x·y dm`, so the tensor is
            `[[ixx, −ixy, −ixz], [−ixy, iyy, −iyz], [−ixz, −iyz, izz]]`.
        source (InertiaSourceName): Where the inertia came from.
        estimated (bool): True when estimated from the planform: give `sail.inertia_kg_m2` or `sail.mass_avl` for a real
            sail.
    """

    mass_kg: float
    center_of_mass_m: list[float]
    inertia_kg_m2: InertiaTensor
    source: InertiaSourceName
    estimated: bool
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        mass_kg = self.mass_kg

        center_of_mass_m = self.center_of_mass_m

        inertia_kg_m2 = self.inertia_kg_m2.to_dict()

        source = self.source.value

        estimated = self.estimated

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "mass_kg": mass_kg,
                "center_of_mass_m": center_of_mass_m,
                "inertia_kg_m2": inertia_kg_m2,
                "source": source,
                "estimated": estimated,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.inertia_tensor import InertiaTensor  # noqa: PLC0415

        d = dict(src_dict)
        mass_kg = d.pop("mass_kg")

        center_of_mass_m = cast(list[float], d.pop("center_of_mass_m"))

        inertia_kg_m2 = InertiaTensor.from_dict(d.pop("inertia_kg_m2"))

        source = InertiaSourceName(d.pop("source"))

        estimated = d.pop("estimated")

        inertia_used = cls(
            mass_kg=mass_kg,
            center_of_mass_m=center_of_mass_m,
            inertia_kg_m2=inertia_kg_m2,
            source=source,
            estimated=estimated,
        )

        inertia_used.additional_properties = d
        return inertia_used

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
