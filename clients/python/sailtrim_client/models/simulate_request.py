from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.analysis_request import AnalysisRequest
    from ..models.gust_point import GustPoint
    from ..models.perturbation_spec import PerturbationSpec


T = TypeVar("T", bound="SimulateRequest")


@_attrs_define
class SimulateRequest:
    """A nonlinear simulation about the trim of a design candidate.

    Attributes:
        analysis (AnalysisRequest): A design candidate to analyse.
        perturbation (None | PerturbationSpec | Unset):
        gust (list[GustPoint] | Unset): A gust profile (default: none).
        duration_s (float | Unset): Simulated time, s (default 60).
        time_step_s (float | Unset): Fixed step of the fourth-order Runge–Kutta integration, s (default 0.01).
        output_interval_s (float | Unset): Interval between recorded samples, s, rounded to whole steps (default 0.1).
    """

    analysis: AnalysisRequest
    perturbation: None | PerturbationSpec | Unset = UNSET
    gust: list[GustPoint] | Unset = UNSET
    duration_s: float | Unset = UNSET
    time_step_s: float | Unset = UNSET
    output_interval_s: float | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.perturbation_spec import PerturbationSpec  # noqa: PLC0415

        analysis = self.analysis.to_dict()

        perturbation: dict[str, Any] | None | Unset
        if isinstance(self.perturbation, Unset):
            perturbation = UNSET
        elif isinstance(self.perturbation, PerturbationSpec):
            perturbation = self.perturbation.to_dict()
        else:
            perturbation = self.perturbation

        gust: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.gust, Unset):
            gust = []
            for gust_item_data in self.gust:
                gust_item = gust_item_data.to_dict()
                gust.append(gust_item)

        duration_s = self.duration_s

        time_step_s = self.time_step_s

        output_interval_s = self.output_interval_s

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "analysis": analysis,
            }
        )
        if perturbation is not UNSET:
            field_dict["perturbation"] = perturbation
        if gust is not UNSET:
            field_dict["gust"] = gust
        if duration_s is not UNSET:
            field_dict["duration_s"] = duration_s
        if time_step_s is not UNSET:
            field_dict["time_step_s"] = time_step_s
        if output_interval_s is not UNSET:
            field_dict["output_interval_s"] = output_interval_s

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.analysis_request import AnalysisRequest  # noqa: PLC0415
        from ..models.gust_point import GustPoint  # noqa: PLC0415
        from ..models.perturbation_spec import PerturbationSpec  # noqa: PLC0415

        d = dict(src_dict)
        analysis = AnalysisRequest.from_dict(d.pop("analysis"))

        def _parse_perturbation(data: object) -> None | PerturbationSpec | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                perturbation_type_0 = PerturbationSpec.from_dict(data)

                return perturbation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PerturbationSpec | Unset, data)

        perturbation = _parse_perturbation(d.pop("perturbation", UNSET))

        _gust = d.pop("gust", UNSET)
        gust: list[GustPoint] | Unset = UNSET
        if _gust is not UNSET:
            gust = []
            for gust_item_data in _gust:
                gust_item = GustPoint.from_dict(gust_item_data)

                gust.append(gust_item)

        duration_s = d.pop("duration_s", UNSET)

        time_step_s = d.pop("time_step_s", UNSET)

        output_interval_s = d.pop("output_interval_s", UNSET)

        simulate_request = cls(
            analysis=analysis,
            perturbation=perturbation,
            gust=gust,
            duration_s=duration_s,
            time_step_s=time_step_s,
            output_interval_s=output_interval_s,
        )

        return simulate_request
