from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.candidate_set import CandidateSet


T = TypeVar("T", bound="Candidate")


@_attrs_define
class Candidate:
    """One candidate: the values it sets.

    Attributes:
        set_ (CandidateSet): JSON pointer into the request → value to put there.
        label (None | str | Unset): A name for the candidate in the results (default: its position).
    """

    set_: CandidateSet
    label: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        set_ = self.set_.to_dict()

        label: None | str | Unset
        if isinstance(self.label, Unset):
            label = UNSET
        else:
            label = self.label

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "set": set_,
            }
        )
        if label is not UNSET:
            field_dict["label"] = label

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.candidate_set import CandidateSet  # noqa: PLC0415

        d = dict(src_dict)
        set_ = CandidateSet.from_dict(d.pop("set"))

        def _parse_label(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        label = _parse_label(d.pop("label", UNSET))

        candidate = cls(
            set_=set_,
            label=label,
        )

        return candidate
