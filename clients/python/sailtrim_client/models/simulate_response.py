from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.analysis_response import AnalysisResponse
    from ..models.simulation_sample import SimulationSample


T = TypeVar("T", bound="SimulateResponse")


@_attrs_define
class SimulateResponse:
    """States over time from a nonlinear simulation about the trim.

    Attributes:
        analysis (AnalysisResponse): The analysis of one candidate.
        state_names (list[str]): The states, each name carrying its unit (angles in degrees).
        steps (int): Runge–Kutta steps taken.
        time_step_s (float): The step, s.
        samples (list[SimulationSample]): The recorded instants.
    """

    analysis: AnalysisResponse
    state_names: list[str]
    steps: int
    time_step_s: float
    samples: list[SimulationSample]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        analysis = self.analysis.to_dict()

        state_names = self.state_names

        steps = self.steps

        time_step_s = self.time_step_s

        samples = []
        for samples_item_data in self.samples:
            samples_item = samples_item_data.to_dict()
            samples.append(samples_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "analysis": analysis,
                "state_names": state_names,
                "steps": steps,
                "time_step_s": time_step_s,
                "samples": samples,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.analysis_response import AnalysisResponse  # noqa: PLC0415
        from ..models.simulation_sample import SimulationSample  # noqa: PLC0415

        d = dict(src_dict)
        analysis = AnalysisResponse.from_dict(d.pop("analysis"))

        state_names = cast(list[str], d.pop("state_names"))

        steps = d.pop("steps")

        time_step_s = d.pop("time_step_s")

        samples = []
        _samples = d.pop("samples")
        for samples_item_data in _samples:
            samples_item = SimulationSample.from_dict(samples_item_data)

            samples.append(samples_item)

        simulate_response = cls(
            analysis=analysis,
            state_names=state_names,
            steps=steps,
            time_step_s=time_step_s,
            samples=samples,
        )

        simulate_response.additional_properties = d
        return simulate_response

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
