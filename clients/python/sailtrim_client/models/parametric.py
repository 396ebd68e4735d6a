from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.tail import Tail
    from ..models.wing import Wing


T = TypeVar("T", bound="Parametric")


@_attrs_define
class Parametric:
    """A wing (root at y = 0, the tether end; tip at y = span) and an optional tail.

    Attributes:
        wing (Wing):
        tail (None | Tail | Unset):
    """

    wing: Wing
    tail: None | Tail | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.tail import Tail  # noqa: PLC0415

        wing = self.wing.to_dict()

        tail: dict[str, Any] | None | Unset
        if isinstance(self.tail, Unset):
            tail = UNSET
        elif isinstance(self.tail, Tail):
            tail = self.tail.to_dict()
        else:
            tail = self.tail

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "wing": wing,
            }
        )
        if tail is not UNSET:
            field_dict["tail"] = tail

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.tail import Tail  # noqa: PLC0415
        from ..models.wing import Wing  # noqa: PLC0415

        d = dict(src_dict)
        wing = Wing.from_dict(d.pop("wing"))

        def _parse_tail(data: object) -> None | Tail | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                tail_type_0 = Tail.from_dict(data)

                return tail_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Tail | Unset, data)

        tail = _parse_tail(d.pop("tail", UNSET))

        parametric = cls(
            wing=wing,
            tail=tail,
        )

        return parametric
