from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.beyond_data import BeyondData
from ..models.wind_source_kind import WindSourceKind
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.held_wind import HeldWind
    from ..models.sounding_source import SoundingSource


T = TypeVar("T", bound="WindSource")


@_attrs_define
class WindSource:
    """Where the wind column of a response came from and how much of the
    answer it covers (the response's `wind_source`).

        Attributes:
            kind (WindSourceKind): What the wind column is.
            rows (int): Rows of the wind table the analysis used (a sounding: its levels with a height and a wind).
            data_altitude_range_m (list[float]): Lowest and highest geometric altitude with data, m.
            beyond_data (BeyondData): Beyond the altitudes the wind data cover.
            held (list[HeldWind]): The points of the answer beyond the data, where the wind of the nearest data altitude was
                held (empty: the answer is all data).
            sounding (None | SoundingSource | Unset):
    """

    kind: WindSourceKind
    rows: int
    data_altitude_range_m: list[float]
    beyond_data: BeyondData
    held: list[HeldWind]
    sounding: None | SoundingSource | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.sounding_source import SoundingSource  # noqa: PLC0415

        kind = self.kind.value

        rows = self.rows

        data_altitude_range_m = self.data_altitude_range_m

        beyond_data = self.beyond_data.value

        held = []
        for held_item_data in self.held:
            held_item = held_item_data.to_dict()
            held.append(held_item)

        sounding: dict[str, Any] | None | Unset
        if isinstance(self.sounding, Unset):
            sounding = UNSET
        elif isinstance(self.sounding, SoundingSource):
            sounding = self.sounding.to_dict()
        else:
            sounding = self.sounding

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "kind": kind,
                "rows": rows,
                "data_altitude_range_m": data_altitude_range_m,
                "beyond_data": beyond_data,
                "held": held,
            }
        )
        if sounding is not UNSET:
            field_dict["sounding"] = sounding

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.held_wind import HeldWind  # noqa: PLC0415
        from ..models.sounding_source import SoundingSource  # noqa: PLC0415

        d = dict(src_dict)
        kind = WindSourceKind(d.pop("kind"))

        rows = d.pop("rows")

        data_altitude_range_m = cast(list[float], d.pop("data_altitude_range_m"))

        beyond_data = BeyondData(d.pop("beyond_data"))

        held = []
        _held = d.pop("held")
        for held_item_data in _held:
            held_item = HeldWind.from_dict(held_item_data)

            held.append(held_item)

        def _parse_sounding(data: object) -> None | SoundingSource | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                sounding_type_0 = SoundingSource.from_dict(data)

                return sounding_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SoundingSource | Unset, data)

        sounding = _parse_sounding(d.pop("sounding", UNSET))

        wind_source = cls(
            kind=kind,
            rows=rows,
            data_altitude_range_m=data_altitude_range_m,
            beyond_data=beyond_data,
            held=held,
            sounding=sounding,
        )

        wind_source.additional_properties = d
        return wind_source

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
