from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..models.sweep_output import SweepOutput
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.analysis_request import AnalysisRequest
    from ..models.candidate import Candidate
    from ..models.grid_axis import GridAxis


T = TypeVar("T", bound="SweepRequest")


@_attrs_define
class SweepRequest:
    """A parametric study: `base` varied over `candidates` × `grid`.

    Attributes:
        base (AnalysisRequest): A design candidate to analyse.
        candidates (list[Candidate] | Unset): Explicit candidates, each a set of JSON pointers into `base` with their
            values.
        grid (list[GridAxis] | Unset): Grid axes: every combination of their values (last axis fastest), for each
            candidate.
        output (SweepOutput | Unset): The report of each point.
        estimate (bool | Unset): Also give the chapter-3 closed-form estimate at each point.
    """

    base: AnalysisRequest
    candidates: list[Candidate] | Unset = UNSET
    grid: list[GridAxis] | Unset = UNSET
    output: SweepOutput | Unset = UNSET
    estimate: bool | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        base = self.base.to_dict()

        candidates: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.candidates, Unset):
            candidates = []
            for candidates_item_data in self.candidates:
                candidates_item = candidates_item_data.to_dict()
                candidates.append(candidates_item)

        grid: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.grid, Unset):
            grid = []
            for grid_item_data in self.grid:
                grid_item = grid_item_data.to_dict()
                grid.append(grid_item)

        output: str | Unset = UNSET
        if not isinstance(self.output, Unset):
            output = self.output.value

        estimate = self.estimate

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "base": base,
            }
        )
        if candidates is not UNSET:
            field_dict["candidates"] = candidates
        if grid is not UNSET:
            field_dict["grid"] = grid
        if output is not UNSET:
            field_dict["output"] = output
        if estimate is not UNSET:
            field_dict["estimate"] = estimate

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.analysis_request import AnalysisRequest  # noqa: PLC0415
        from ..models.candidate import Candidate  # noqa: PLC0415
        from ..models.grid_axis import GridAxis  # noqa: PLC0415

        d = dict(src_dict)
        base = AnalysisRequest.from_dict(d.pop("base"))

        _candidates = d.pop("candidates", UNSET)
        candidates: list[Candidate] | Unset = UNSET
        if _candidates is not UNSET:
            candidates = []
            for candidates_item_data in _candidates:
                candidates_item = Candidate.from_dict(candidates_item_data)

                candidates.append(candidates_item)

        _grid = d.pop("grid", UNSET)
        grid: list[GridAxis] | Unset = UNSET
        if _grid is not UNSET:
            grid = []
            for grid_item_data in _grid:
                grid_item = GridAxis.from_dict(grid_item_data)

                grid.append(grid_item)

        _output = d.pop("output", UNSET)
        output: SweepOutput | Unset
        if isinstance(_output, Unset):
            output = UNSET
        else:
            output = SweepOutput(_output)

        estimate = d.pop("estimate", UNSET)

        sweep_request = cls(
            base=base,
            candidates=candidates,
            grid=grid,
            output=output,
            estimate=estimate,
        )

        return sweep_request
