from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.tether_point import TetherPoint


T = TypeVar("T", bound="TetherReport")


@_attrs_define
class TetherReport:
    """The tether with mass and drag (present when the line has either).

    Attributes:
        top_tension_n (list[float]): The line's force on the balloon, O frame [along wind, up, cross wind], N.
        top_tension_magnitude_n (float): Magnitude of the line's force on the balloon, N.
        bottom_tension_n (list[float]): The line's pull on the sail, O frame [along wind, up, cross wind], N.
        bottom_tension_magnitude_n (float): Magnitude of the line's pull on the sail, N.
        weight_n (float): The line's weight, N.
        drag_n (float): Magnitude of the air's total force on the line, N.
        drag_vector_n (list[float]): The air's total force on the line, O frame [along wind, up, cross wind], N.
        top_inclination_deg (float): Angle of the line from the vertical at the balloon, degrees.
        bottom_inclination_deg (float): Angle of the line from the vertical at the sail, degrees.
        shape (list[TetherPoint]): Eleven points from the sail up to the balloon.
        guidance_lost_n (float | None | Unset): Guidance of the same request with a massless, dragless line minus this
            one, N (with `tether.compare_massless`).
    """

    top_tension_n: list[float]
    top_tension_magnitude_n: float
    bottom_tension_n: list[float]
    bottom_tension_magnitude_n: float
    weight_n: float
    drag_n: float
    drag_vector_n: list[float]
    top_inclination_deg: float
    bottom_inclination_deg: float
    shape: list[TetherPoint]
    guidance_lost_n: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        top_tension_n = self.top_tension_n

        top_tension_magnitude_n = self.top_tension_magnitude_n

        bottom_tension_n = self.bottom_tension_n

        bottom_tension_magnitude_n = self.bottom_tension_magnitude_n

        weight_n = self.weight_n

        drag_n = self.drag_n

        drag_vector_n = self.drag_vector_n

        top_inclination_deg = self.top_inclination_deg

        bottom_inclination_deg = self.bottom_inclination_deg

        shape = []
        for shape_item_data in self.shape:
            shape_item = shape_item_data.to_dict()
            shape.append(shape_item)

        guidance_lost_n: float | None | Unset
        if isinstance(self.guidance_lost_n, Unset):
            guidance_lost_n = UNSET
        else:
            guidance_lost_n = self.guidance_lost_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "top_tension_n": top_tension_n,
                "top_tension_magnitude_n": top_tension_magnitude_n,
                "bottom_tension_n": bottom_tension_n,
                "bottom_tension_magnitude_n": bottom_tension_magnitude_n,
                "weight_n": weight_n,
                "drag_n": drag_n,
                "drag_vector_n": drag_vector_n,
                "top_inclination_deg": top_inclination_deg,
                "bottom_inclination_deg": bottom_inclination_deg,
                "shape": shape,
            }
        )
        if guidance_lost_n is not UNSET:
            field_dict["guidance_lost_n"] = guidance_lost_n

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.tether_point import TetherPoint  # noqa: PLC0415

        d = dict(src_dict)
        top_tension_n = cast(list[float], d.pop("top_tension_n"))

        top_tension_magnitude_n = d.pop("top_tension_magnitude_n")

        bottom_tension_n = cast(list[float], d.pop("bottom_tension_n"))

        bottom_tension_magnitude_n = d.pop("bottom_tension_magnitude_n")

        weight_n = d.pop("weight_n")

        drag_n = d.pop("drag_n")

        drag_vector_n = cast(list[float], d.pop("drag_vector_n"))

        top_inclination_deg = d.pop("top_inclination_deg")

        bottom_inclination_deg = d.pop("bottom_inclination_deg")

        shape = []
        _shape = d.pop("shape")
        for shape_item_data in _shape:
            shape_item = TetherPoint.from_dict(shape_item_data)

            shape.append(shape_item)

        def _parse_guidance_lost_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        guidance_lost_n = _parse_guidance_lost_n(d.pop("guidance_lost_n", UNSET))

        tether_report = cls(
            top_tension_n=top_tension_n,
            top_tension_magnitude_n=top_tension_magnitude_n,
            bottom_tension_n=bottom_tension_n,
            bottom_tension_magnitude_n=bottom_tension_magnitude_n,
            weight_n=weight_n,
            drag_n=drag_n,
            drag_vector_n=drag_vector_n,
            top_inclination_deg=top_inclination_deg,
            bottom_inclination_deg=bottom_inclination_deg,
            shape=shape,
            guidance_lost_n=guidance_lost_n,
        )

        tether_report.additional_properties = d
        return tether_report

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
