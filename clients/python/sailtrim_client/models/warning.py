from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="Warning_")


@_attrs_define
class Warning_:
    """Something accepted but approximated or left out.

    Attributes:
        pointer (str): JSON pointer (RFC 6901) to the request field the warning concerns.
        message (str): What is approximated or left out, and how much it may change the answer.
        avl_line (int | None | Unset): For an AVL file (`geometry.avl`): the 1-based line of the keyword or data line
            concerned.
        keyword (None | str | Unset): For an AVL file: the keyword (`BODY`, `DESIGN`, `AFILE`, `CLAF`, …) or header item
            (`iYsym`).
    """

    pointer: str
    message: str
    avl_line: int | None | Unset = UNSET
    keyword: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        pointer = self.pointer

        message = self.message

        avl_line: int | None | Unset
        if isinstance(self.avl_line, Unset):
            avl_line = UNSET
        else:
            avl_line = self.avl_line

        keyword: None | str | Unset
        if isinstance(self.keyword, Unset):
            keyword = UNSET
        else:
            keyword = self.keyword

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "pointer": pointer,
                "message": message,
            }
        )
        if avl_line is not UNSET:
            field_dict["avl_line"] = avl_line
        if keyword is not UNSET:
            field_dict["keyword"] = keyword

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        pointer = d.pop("pointer")

        message = d.pop("message")

        def _parse_avl_line(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        avl_line = _parse_avl_line(d.pop("avl_line", UNSET))

        def _parse_keyword(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        keyword = _parse_keyword(d.pop("keyword", UNSET))

        warning = cls(
            pointer=pointer,
            message=message,
            avl_line=avl_line,
            keyword=keyword,
        )

        warning.additional_properties = d
        return warning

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
