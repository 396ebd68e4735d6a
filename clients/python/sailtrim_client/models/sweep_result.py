from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.analysis_response import AnalysisResponse
    from ..models.estimate_response import EstimateResponse
    from ..models.failure import Failure
    from ..models.point_summary import PointSummary
    from ..models.sweep_result_coordinates import SweepResultCoordinates


T = TypeVar("T", bound="SweepResult")


@_attrs_define
class SweepResult:
    """One point of a sweep.

    Attributes:
        index (int): Position in input order (candidates outermost, the last grid axis fastest).
        coordinates (SweepResultCoordinates): JSON pointer → value of everything this point sets.
        candidate (None | str | Unset): The candidate's label, when the sweep has candidates.
        result (AnalysisResponse | None | Unset):
        summary (None | PointSummary | Unset):
        estimate (EstimateResponse | None | Unset):
        error (Failure | None | Unset):
    """

    index: int
    coordinates: SweepResultCoordinates
    candidate: None | str | Unset = UNSET
    result: AnalysisResponse | None | Unset = UNSET
    summary: None | PointSummary | Unset = UNSET
    estimate: EstimateResponse | None | Unset = UNSET
    error: Failure | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.analysis_response import AnalysisResponse  # noqa: PLC0415
        from ..models.estimate_response import EstimateResponse  # noqa: PLC0415
        from ..models.failure import Failure  # noqa: PLC0415
        from ..models.point_summary import PointSummary  # noqa: PLC0415

        index = self.index

        coordinates = self.coordinates.to_dict()

        candidate: None | str | Unset
        if isinstance(self.candidate, Unset):
            candidate = UNSET
        else:
            candidate = self.candidate

        result: dict[str, Any] | None | Unset
        if isinstance(self.result, Unset):
            result = UNSET
        elif isinstance(self.result, AnalysisResponse):
            result = self.result.to_dict()
        else:
            result = self.result

        summary: dict[str, Any] | None | Unset
        if isinstance(self.summary, Unset):
            summary = UNSET
        elif isinstance(self.summary, PointSummary):
            summary = self.summary.to_dict()
        else:
            summary = self.summary

        estimate: dict[str, Any] | None | Unset
        if isinstance(self.estimate, Unset):
            estimate = UNSET
        elif isinstance(self.estimate, EstimateResponse):
            estimate = self.estimate.to_dict()
        else:
            estimate = self.estimate

        error: dict[str, Any] | None | Unset
        if isinstance(self.error, Unset):
            error = UNSET
        elif isinstance(self.error, Failure):
            error = self.error.to_dict()
        else:
            error = self.error

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "index": index,
                "coordinates": coordinates,
            }
        )
        if candidate is not UNSET:
            field_dict["candidate"] = candidate
        if result is not UNSET:
            field_dict["result"] = result
        if summary is not UNSET:
            field_dict["summary"] = summary
        if estimate is not UNSET:
            field_dict["estimate"] = estimate
        if error is not UNSET:
            field_dict["error"] = error

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.analysis_response import AnalysisResponse  # noqa: PLC0415
        from ..models.estimate_response import EstimateResponse  # noqa: PLC0415
        from ..models.failure import Failure  # noqa: PLC0415
        from ..models.point_summary import PointSummary  # noqa: PLC0415
        from ..models.sweep_result_coordinates import SweepResultCoordinates  # noqa: PLC0415

        d = dict(src_dict)
        index = d.pop("index")

        coordinates = SweepResultCoordinates.from_dict(d.pop("coordinates"))

        def _parse_candidate(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        candidate = _parse_candidate(d.pop("candidate", UNSET))

        def _parse_result(data: object) -> AnalysisResponse | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                result_type_0 = AnalysisResponse.from_dict(data)

                return result_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AnalysisResponse | None | Unset, data)

        result = _parse_result(d.pop("result", UNSET))

        def _parse_summary(data: object) -> None | PointSummary | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                summary_type_0 = PointSummary.from_dict(data)

                return summary_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PointSummary | Unset, data)

        summary = _parse_summary(d.pop("summary", UNSET))

        def _parse_estimate(data: object) -> EstimateResponse | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                estimate_type_0 = EstimateResponse.from_dict(data)

                return estimate_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EstimateResponse | None | Unset, data)

        estimate = _parse_estimate(d.pop("estimate", UNSET))

        def _parse_error(data: object) -> Failure | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                error_type_0 = Failure.from_dict(data)

                return error_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Failure | None | Unset, data)

        error = _parse_error(d.pop("error", UNSET))

        sweep_result = cls(
            index=index,
            coordinates=coordinates,
            candidate=candidate,
            result=result,
            summary=summary,
            estimate=estimate,
            error=error,
        )

        sweep_result.additional_properties = d
        return sweep_result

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
