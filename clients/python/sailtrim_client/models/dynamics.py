from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.dynamics_reason import DynamicsReason
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.inertia_used import InertiaUsed
    from ..models.mode import Mode


T = TypeVar("T", bound="Dynamics")


@_attrs_define
class Dynamics:
    """The modes of balloon + tether + sail about the trim (`"dynamics": true`).

    Attributes:
        inertia (InertiaUsed): The mass properties the dynamics used.
        modes (list[Mode]): By decreasing real part of the eigenvalue (the least stable first).
        cable_approximated (bool): A tether with mass or drag entered as its quasi-static end-force law: the steady
            line's end forces as functions of where its ends are, linearized about the trim (the chord's length becomes the
            state `cable_chord_stretch`); the line's own inertia and the drag of its own motion are left out
            (docs/physics.md §12).
        dynamically_stable (bool | None | Unset): Every mode that is not neutral decays (null when the modes could not
            be computed).
        least_damped_mode (int | None | Unset): Index in `modes` of the non-neutral mode with the smallest damping
            ratio.
        cable_axial_stiffness_n_m (float | None | Unset): With such a line: its stiffness along the chord at the trim,
            N/m (how hard it resists its ends moving apart; a sagging line gives way, a straight one would not). Null for
            the straight tether.
        trim_residual_mps2 (float | None | Unset): Largest acceleration the equations of motion leave at the trim, m/s²
            (null without modes).
        failure (None | str | Unset): Why the modes could not be computed (the equilibrium stands); null when they were.
        failure_reason (DynamicsReason | None | Unset):
    """

    inertia: InertiaUsed
    modes: list[Mode]
    cable_approximated: bool
    dynamically_stable: bool | None | Unset = UNSET
    least_damped_mode: int | None | Unset = UNSET
    cable_axial_stiffness_n_m: float | None | Unset = UNSET
    trim_residual_mps2: float | None | Unset = UNSET
    failure: None | str | Unset = UNSET
    failure_reason: DynamicsReason | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        inertia = self.inertia.to_dict()

        modes = []
        for modes_item_data in self.modes:
            modes_item = modes_item_data.to_dict()
            modes.append(modes_item)

        cable_approximated = self.cable_approximated

        dynamically_stable: bool | None | Unset
        if isinstance(self.dynamically_stable, Unset):
            dynamically_stable = UNSET
        else:
            dynamically_stable = self.dynamically_stable

        least_damped_mode: int | None | Unset
        if isinstance(self.least_damped_mode, Unset):
            least_damped_mode = UNSET
        else:
            least_damped_mode = self.least_damped_mode

        cable_axial_stiffness_n_m: float | None | Unset
        if isinstance(self.cable_axial_stiffness_n_m, Unset):
            cable_axial_stiffness_n_m = UNSET
        else:
            cable_axial_stiffness_n_m = self.cable_axial_stiffness_n_m

        trim_residual_mps2: float | None | Unset
        if isinstance(self.trim_residual_mps2, Unset):
            trim_residual_mps2 = UNSET
        else:
            trim_residual_mps2 = self.trim_residual_mps2

        failure: None | str | Unset
        if isinstance(self.failure, Unset):
            failure = UNSET
        else:
            failure = self.failure

        failure_reason: None | str | Unset
        if isinstance(self.failure_reason, Unset):
            failure_reason = UNSET
        elif isinstance(self.failure_reason, DynamicsReason):
            failure_reason = self.failure_reason.value
        else:
            failure_reason = self.failure_reason

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "inertia": inertia,
                "modes": modes,
                "cable_approximated": cable_approximated,
            }
        )
        if dynamically_stable is not UNSET:
            field_dict["dynamically_stable"] = dynamically_stable
        if least_damped_mode is not UNSET:
            field_dict["least_damped_mode"] = least_damped_mode
        if cable_axial_stiffness_n_m is not UNSET:
            field_dict["cable_axial_stiffness_n_m"] = cable_axial_stiffness_n_m
        if trim_residual_mps2 is not UNSET:
            field_dict["trim_residual_mps2"] = trim_residual_mps2
        if failure is not UNSET:
            field_dict["failure"] = failure
        if failure_reason is not UNSET:
            field_dict["failure_reason"] = failure_reason

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.inertia_used import InertiaUsed  # noqa: PLC0415
        from ..models.mode import Mode  # noqa: PLC0415

        d = dict(src_dict)
        inertia = InertiaUsed.from_dict(d.pop("inertia"))

        modes = []
        _modes = d.pop("modes")
        for modes_item_data in _modes:
            modes_item = Mode.from_dict(modes_item_data)

            modes.append(modes_item)

        cable_approximated = d.pop("cable_approximated")

        def _parse_dynamically_stable(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        dynamically_stable = _parse_dynamically_stable(d.pop("dynamically_stable", UNSET))

        def _parse_least_damped_mode(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        least_damped_mode = _parse_least_damped_mode(d.pop("least_damped_mode", UNSET))

        def _parse_cable_axial_stiffness_n_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        cable_axial_stiffness_n_m = _parse_cable_axial_stiffness_n_m(d.pop("cable_axial_stiffness_n_m", UNSET))

        def _parse_trim_residual_mps2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        trim_residual_mps2 = _parse_trim_residual_mps2(d.pop("trim_residual_mps2", UNSET))

        def _parse_failure(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        failure = _parse_failure(d.pop("failure", UNSET))

        def _parse_failure_reason(data: object) -> DynamicsReason | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                failure_reason_type_0 = DynamicsReason(data)

                return failure_reason_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DynamicsReason | None | Unset, data)

        failure_reason = _parse_failure_reason(d.pop("failure_reason", UNSET))

        dynamics = cls(
            inertia=inertia,
            modes=modes,
            cable_approximated=cable_approximated,
            dynamically_stable=dynamically_stable,
            least_damped_mode=least_damped_mode,
            cable_axial_stiffness_n_m=cable_axial_stiffness_n_m,
            trim_residual_mps2=trim_residual_mps2,
            failure=failure,
            failure_reason=failure_reason,
        )

        dynamics.additional_properties = d
        return dynamics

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
