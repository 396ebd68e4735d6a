from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="Residuals")


@_attrs_define
class Residuals:
    """The scaled residuals of the eleven equations at the solver's last
    iterate: forces / sail weight, moments / (sail weight × reference span),
    the tether line in km, the control in its own unit (rad or CL). A
    residual that was not finite is absent.

        Attributes:
            sail_force_x (float | None | Unset): Sail force balance, body x.
            sail_force_y (float | None | Unset): Sail force balance, body y.
            sail_force_z (float | None | Unset): Sail force balance, body z.
            sail_moment_x (float | None | Unset): Sail moment balance about the CM, body x.
            sail_moment_y (float | None | Unset): Sail moment balance about the CM, body y.
            sail_moment_z (float | None | Unset): Sail moment balance about the CM, body z.
            balloon_force_east (float | None | Unset): Balloon force balance, east.
            balloon_force_north (float | None | Unset): Balloon force balance, north.
            balloon_force_up (float | None | Unset): Balloon force balance, up.
            tether_geometry (float | None | Unset): The tether's length condition, km.
            control (float | None | Unset): The control equation.
    """

    sail_force_x: float | None | Unset = UNSET
    sail_force_y: float | None | Unset = UNSET
    sail_force_z: float | None | Unset = UNSET
    sail_moment_x: float | None | Unset = UNSET
    sail_moment_y: float | None | Unset = UNSET
    sail_moment_z: float | None | Unset = UNSET
    balloon_force_east: float | None | Unset = UNSET
    balloon_force_north: float | None | Unset = UNSET
    balloon_force_up: float | None | Unset = UNSET
    tether_geometry: float | None | Unset = UNSET
    control: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        sail_force_x: float | None | Unset
        if isinstance(self.sail_force_x, Unset):
            sail_force_x = UNSET
        else:
            sail_force_x = self.sail_force_x

        sail_force_y: float | None | Unset
        if isinstance(self.sail_force_y, Unset):
            sail_force_y = UNSET
        else:
            sail_force_y = self.sail_force_y

        sail_force_z: float | None | Unset
        if isinstance(self.sail_force_z, Unset):
            sail_force_z = UNSET
        else:
            sail_force_z = self.sail_force_z

        sail_moment_x: float | None | Unset
        if isinstance(self.sail_moment_x, Unset):
            sail_moment_x = UNSET
        else:
            sail_moment_x = self.sail_moment_x

        sail_moment_y: float | None | Unset
        if isinstance(self.sail_moment_y, Unset):
            sail_moment_y = UNSET
        else:
            sail_moment_y = self.sail_moment_y

        sail_moment_z: float | None | Unset
        if isinstance(self.sail_moment_z, Unset):
            sail_moment_z = UNSET
        else:
            sail_moment_z = self.sail_moment_z

        balloon_force_east: float | None | Unset
        if isinstance(self.balloon_force_east, Unset):
            balloon_force_east = UNSET
        else:
            balloon_force_east = self.balloon_force_east

        balloon_force_north: float | None | Unset
        if isinstance(self.balloon_force_north, Unset):
            balloon_force_north = UNSET
        else:
            balloon_force_north = self.balloon_force_north

        balloon_force_up: float | None | Unset
        if isinstance(self.balloon_force_up, Unset):
            balloon_force_up = UNSET
        else:
            balloon_force_up = self.balloon_force_up

        tether_geometry: float | None | Unset
        if isinstance(self.tether_geometry, Unset):
            tether_geometry = UNSET
        else:
            tether_geometry = self.tether_geometry

        control: float | None | Unset
        if isinstance(self.control, Unset):
            control = UNSET
        else:
            control = self.control

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({})
        if sail_force_x is not UNSET:
            field_dict["sail_force_x"] = sail_force_x
        if sail_force_y is not UNSET:
            field_dict["sail_force_y"] = sail_force_y
        if sail_force_z is not UNSET:
            field_dict["sail_force_z"] = sail_force_z
        if sail_moment_x is not UNSET:
            field_dict["sail_moment_x"] = sail_moment_x
        if sail_moment_y is not UNSET:
            field_dict["sail_moment_y"] = sail_moment_y
        if sail_moment_z is not UNSET:
            field_dict["sail_moment_z"] = sail_moment_z
        if balloon_force_east is not UNSET:
            field_dict["balloon_force_east"] = balloon_force_east
        if balloon_force_north is not UNSET:
            field_dict["balloon_force_north"] = balloon_force_north
        if balloon_force_up is not UNSET:
            field_dict["balloon_force_up"] = balloon_force_up
        if tether_geometry is not UNSET:
            field_dict["tether_geometry"] = tether_geometry
        if control is not UNSET:
            field_dict["control"] = control

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_sail_force_x(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sail_force_x = _parse_sail_force_x(d.pop("sail_force_x", UNSET))

        def _parse_sail_force_y(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sail_force_y = _parse_sail_force_y(d.pop("sail_force_y", UNSET))

        def _parse_sail_force_z(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sail_force_z = _parse_sail_force_z(d.pop("sail_force_z", UNSET))

        def _parse_sail_moment_x(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sail_moment_x = _parse_sail_moment_x(d.pop("sail_moment_x", UNSET))

        def _parse_sail_moment_y(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sail_moment_y = _parse_sail_moment_y(d.pop("sail_moment_y", UNSET))

        def _parse_sail_moment_z(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sail_moment_z = _parse_sail_moment_z(d.pop("sail_moment_z", UNSET))

        def _parse_balloon_force_east(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        balloon_force_east = _parse_balloon_force_east(d.pop("balloon_force_east", UNSET))

        def _parse_balloon_force_north(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        balloon_force_north = _parse_balloon_force_north(d.pop("balloon_force_north", UNSET))

        def _parse_balloon_force_up(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        balloon_force_up = _parse_balloon_force_up(d.pop("balloon_force_up", UNSET))

        def _parse_tether_geometry(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        tether_geometry = _parse_tether_geometry(d.pop("tether_geometry", UNSET))

        def _parse_control(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        control = _parse_control(d.pop("control", UNSET))

        residuals = cls(
            sail_force_x=sail_force_x,
            sail_force_y=sail_force_y,
            sail_force_z=sail_force_z,
            sail_moment_x=sail_moment_x,
            sail_moment_y=sail_moment_y,
            sail_moment_z=sail_moment_z,
            balloon_force_east=balloon_force_east,
            balloon_force_north=balloon_force_north,
            balloon_force_up=balloon_force_up,
            tether_geometry=tether_geometry,
            control=control,
        )

        residuals.additional_properties = d
        return residuals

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
