from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="SoundingSource")


@_attrs_define
class SoundingSource:
    """Where a wind column came from and what it covers.

    Attributes:
        format_ (str): The format read (`wyoming_list`, `wyoming_csv`, `igra2`).
        levels (int): Levels in the wind table.
        skipped_levels (int): Levels read but left out: without a wind, without a height, or at an altitude already in
            the table.
        data_altitude_range_m (list[float]): Lowest and highest geometric altitude of the data, m.
        station (None | str | Unset): Station identifier (Wyoming number and id, IGRA2 id); absent when the text carries
            none (Wyoming CSV).
        station_name (None | str | Unset): Station name, where the text gives one (Wyoming TEXT:LIST).
        time (None | str | Unset): UTC time, ISO 8601 (nominal time; Wyoming CSV: the release time).
        latitude_deg (float | None | Unset): Station latitude, degrees north.
        longitude_deg (float | None | Unset): Station longitude, degrees east.
    """

    format_: str
    levels: int
    skipped_levels: int
    data_altitude_range_m: list[float]
    station: None | str | Unset = UNSET
    station_name: None | str | Unset = UNSET
    time: None | str | Unset = UNSET
    latitude_deg: float | None | Unset = UNSET
    longitude_deg: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        format_ = self.format_

        levels = self.levels

        skipped_levels = self.skipped_levels

        data_altitude_range_m = self.data_altitude_range_m

        station: None | str | Unset
        if isinstance(self.station, Unset):
            station = UNSET
        else:
            station = self.station

        station_name: None | str | Unset
        if isinstance(self.station_name, Unset):
            station_name = UNSET
        else:
            station_name = self.station_name

        time: None | str | Unset
        if isinstance(self.time, Unset):
            time = UNSET
        else:
            time = self.time

        latitude_deg: float | None | Unset
        if isinstance(self.latitude_deg, Unset):
            latitude_deg = UNSET
        else:
            latitude_deg = self.latitude_deg

        longitude_deg: float | None | Unset
        if isinstance(self.longitude_deg, Unset):
            longitude_deg = UNSET
        else:
            longitude_deg = self.longitude_deg

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "format": format_,
                "levels": levels,
                "skipped_levels": skipped_levels,
                "data_altitude_range_m": data_altitude_range_m,
            }
        )
        if station is not UNSET:
            field_dict["station"] = station
        if station_name is not UNSET:
            field_dict["station_name"] = station_name
        if time is not UNSET:
            field_dict["time"] = time
        if latitude_deg is not UNSET:
            field_dict["latitude_deg"] = latitude_deg
        if longitude_deg is not UNSET:
            field_dict["longitude_deg"] = longitude_deg

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        format_ = d.pop("format")

        levels = d.pop("levels")

        skipped_levels = d.pop("skipped_levels")

        data_altitude_range_m = cast(list[float], d.pop("data_altitude_range_m"))

        def _parse_station(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        station = _parse_station(d.pop("station", UNSET))

        def _parse_station_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        station_name = _parse_station_name(d.pop("station_name", UNSET))

        def _parse_time(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        time = _parse_time(d.pop("time", UNSET))

        def _parse_latitude_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        latitude_deg = _parse_latitude_deg(d.pop("latitude_deg", UNSET))

        def _parse_longitude_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        longitude_deg = _parse_longitude_deg(d.pop("longitude_deg", UNSET))

        sounding_source = cls(
            format_=format_,
            levels=levels,
            skipped_levels=skipped_levels,
            data_altitude_range_m=data_altitude_range_m,
            station=station,
            station_name=station_name,
            time=time,
            latitude_deg=latitude_deg,
            longitude_deg=longitude_deg,
        )

        sounding_source.additional_properties = d
        return sounding_source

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
