from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.flow_condition import FlowCondition
    from ..models.geometry import Geometry


T = TypeVar("T", bound="VlmRequest")


@_attrs_define
class VlmRequest:
    """A geometry and the condition to analyse it at.

    Attributes:
        geometry (Geometry): A sail or wing geometry: exactly one of `parametric`, `surfaces` (with
            `reference`) or `avl`.

            Geometry axes (AVL's): x aft along the chord, y spanwise, z normal, metres.
        condition (FlowCondition | Unset): Flow condition. Angles in degrees; rates normalised (p·b/2V, q·c/2V, r·b/2V,
            stability axes); control deflections by control name, degrees, positive by
            the right-hand rule about the hinge axis (trailing edge towards −z for a
            surface defined towards +y).
        trim (None | str | Unset): Trim this control to Cm = 0 about the reference point at the given α.
        trailing_leg_forces (bool | Unset): Include the forces on the trailing legs over the surface (AVL's `LTRFORCE`,
            OPER option `T`; AVL 3.52 starts with it off, AVL 3.40 on). Changes the side force, roll and yaw moments in
            sideslip and with roll or yaw rates, and so the lateral rate derivatives; not the lift, Cm or the Trefftz drag.
            Default false.
    """

    geometry: Geometry
    condition: FlowCondition | Unset = UNSET
    trim: None | str | Unset = UNSET
    trailing_leg_forces: bool | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        geometry = self.geometry.to_dict()

        condition: dict[str, Any] | Unset = UNSET
        if not isinstance(self.condition, Unset):
            condition = self.condition.to_dict()

        trim: None | str | Unset
        if isinstance(self.trim, Unset):
            trim = UNSET
        else:
            trim = self.trim

        trailing_leg_forces = self.trailing_leg_forces

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "geometry": geometry,
            }
        )
        if condition is not UNSET:
            field_dict["condition"] = condition
        if trim is not UNSET:
            field_dict["trim"] = trim
        if trailing_leg_forces is not UNSET:
            field_dict["trailing_leg_forces"] = trailing_leg_forces

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.flow_condition import FlowCondition  # noqa: PLC0415
        from ..models.geometry import Geometry  # noqa: PLC0415

        d = dict(src_dict)
        geometry = Geometry.from_dict(d.pop("geometry"))

        _condition = d.pop("condition", UNSET)
        condition: FlowCondition | Unset
        if isinstance(_condition, Unset):
            condition = UNSET
        else:
            condition = FlowCondition.from_dict(_condition)

        def _parse_trim(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        trim = _parse_trim(d.pop("trim", UNSET))

        trailing_leg_forces = d.pop("trailing_leg_forces", UNSET)

        vlm_request = cls(
            geometry=geometry,
            condition=condition,
            trim=trim,
            trailing_leg_forces=trailing_leg_forces,
        )

        return vlm_request
