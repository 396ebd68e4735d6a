from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.perturbation_spec_states import PerturbationSpecStates


T = TypeVar("T", bound="PerturbationSpec")


@_attrs_define
class PerturbationSpec:
    """Where a simulation starts: along a mode, or from named state offsets.

    Attributes:
        mode (int | None | Unset): Index of the mode (as in the analysis' `dynamics.modes`) to start along: the real
            part of its eigenvector.
        amplitude_deg (float | None | Unset): With `mode`: the largest angle (tether or attitude) of the start, degrees
            (default 0.1).
        states (PerturbationSpecStates | Unset): Offsets of named states from the trim, in the units their names carry
            (e.g. `{"sail_rotation_span_y_deg": 1}`).
    """

    mode: int | None | Unset = UNSET
    amplitude_deg: float | None | Unset = UNSET
    states: PerturbationSpecStates | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        mode: int | None | Unset
        if isinstance(self.mode, Unset):
            mode = UNSET
        else:
            mode = self.mode

        amplitude_deg: float | None | Unset
        if isinstance(self.amplitude_deg, Unset):
            amplitude_deg = UNSET
        else:
            amplitude_deg = self.amplitude_deg

        states: dict[str, Any] | Unset = UNSET
        if not isinstance(self.states, Unset):
            states = self.states.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if mode is not UNSET:
            field_dict["mode"] = mode
        if amplitude_deg is not UNSET:
            field_dict["amplitude_deg"] = amplitude_deg
        if states is not UNSET:
            field_dict["states"] = states

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.perturbation_spec_states import PerturbationSpecStates  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_mode(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        mode = _parse_mode(d.pop("mode", UNSET))

        def _parse_amplitude_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        amplitude_deg = _parse_amplitude_deg(d.pop("amplitude_deg", UNSET))

        _states = d.pop("states", UNSET)
        states: PerturbationSpecStates | Unset
        if isinstance(_states, Unset):
            states = UNSET
        else:
            states = PerturbationSpecStates.from_dict(_states)

        perturbation_spec = cls(
            mode=mode,
            amplitude_deg=amplitude_deg,
            states=states,
        )

        return perturbation_spec
