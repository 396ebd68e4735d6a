from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.sweep_result import SweepResult


T = TypeVar("T", bound="SweepResponse")


@_attrs_define
class SweepResponse:
    """A whole sweep, in input order (the answer without streaming).

    Attributes:
        points (int): Points in the sweep.
        succeeded (int): Points with an analysis.
        failed (int): Points with an `error` entry.
        elapsed_s (float): Wall time of the sweep, s.
        results (list[SweepResult]): One entry per point, in input order.
    """

    points: int
    succeeded: int
    failed: int
    elapsed_s: float
    results: list[SweepResult]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        points = self.points

        succeeded = self.succeeded

        failed = self.failed

        elapsed_s = self.elapsed_s

        results = []
        for results_item_data in self.results:
            results_item = results_item_data.to_dict()
            results.append(results_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "points": points,
                "succeeded": succeeded,
                "failed": failed,
                "elapsed_s": elapsed_s,
                "results": results,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.sweep_result import SweepResult  # noqa: PLC0415

        d = dict(src_dict)
        points = d.pop("points")

        succeeded = d.pop("succeeded")

        failed = d.pop("failed")

        elapsed_s = d.pop("elapsed_s")

        results = []
        _results = d.pop("results")
        for results_item_data in _results:
            results_item = SweepResult.from_dict(results_item_data)

            results.append(results_item)

        sweep_response = cls(
            points=points,
            succeeded=succeeded,
            failed=failed,
            elapsed_s=elapsed_s,
            results=results,
        )

        sweep_response.additional_properties = d
        return sweep_response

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
