from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..models.sounding_format import SoundingFormat
from ..types import UNSET, Unset

T = TypeVar("T", bound="Sounding")


@_attrs_define
class Sounding:
    """A radiosonde sounding's text.

    Attributes:
        text (str): The whole text: a Wyoming TEXT:LIST page, a Wyoming TEXT:CSV answer, or IGRA2 v2 data records (the
            first sounding of the text is used).
        format_ (SoundingFormat | Unset): The layouts a sounding's text may have.
    """

    text: str
    format_: SoundingFormat | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        text = self.text

        format_: str | Unset = UNSET
        if not isinstance(self.format_, Unset):
            format_ = self.format_.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "text": text,
            }
        )
        if format_ is not UNSET:
            field_dict["format"] = format_

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        text = d.pop("text")

        _format_ = d.pop("format", UNSET)
        format_: SoundingFormat | Unset
        if isinstance(_format_, Unset):
            format_ = UNSET
        else:
            format_ = SoundingFormat(_format_)

        sounding = cls(
            text=text,
            format_=format_,
        )

        return sounding
