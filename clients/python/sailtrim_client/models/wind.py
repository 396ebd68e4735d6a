from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.beyond_data import BeyondData
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.sounding import Sounding
    from ..models.wind_components import WindComponents
    from ..models.wind_speed_direction import WindSpeedDirection


T = TypeVar("T", bound="Wind")


@_attrs_define
class Wind:
    """The wind: a table of rows, or a radiosonde sounding as its text (exactly one of the two).

    Attributes:
        profile (list[WindComponents | WindSpeedDirection] | Unset): Rows in strictly increasing altitude; linear
            between rows, held outside the table.
        sounding (None | Sounding | Unset):
        beyond_data (BeyondData | Unset): Beyond the altitudes the wind data cover.
    """

    profile: list[WindComponents | WindSpeedDirection] | Unset = UNSET
    sounding: None | Sounding | Unset = UNSET
    beyond_data: BeyondData | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.sounding import Sounding  # noqa: PLC0415
        from ..models.wind_components import WindComponents  # noqa: PLC0415

        profile: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.profile, Unset):
            profile = []
            for profile_item_data in self.profile:
                profile_item: dict[str, Any]
                if isinstance(profile_item_data, WindComponents):
                    profile_item = profile_item_data.to_dict()
                else:
                    profile_item = profile_item_data.to_dict()

                profile.append(profile_item)

        sounding: dict[str, Any] | None | Unset
        if isinstance(self.sounding, Unset):
            sounding = UNSET
        elif isinstance(self.sounding, Sounding):
            sounding = self.sounding.to_dict()
        else:
            sounding = self.sounding

        beyond_data: str | Unset = UNSET
        if not isinstance(self.beyond_data, Unset):
            beyond_data = self.beyond_data.value

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if profile is not UNSET:
            field_dict["profile"] = profile
        if sounding is not UNSET:
            field_dict["sounding"] = sounding
        if beyond_data is not UNSET:
            field_dict["beyond_data"] = beyond_data

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.sounding import Sounding  # noqa: PLC0415
        from ..models.wind_components import WindComponents  # noqa: PLC0415
        from ..models.wind_speed_direction import WindSpeedDirection  # noqa: PLC0415

        d = dict(src_dict)
        _profile = d.pop("profile", UNSET)
        profile: list[WindComponents | WindSpeedDirection] | Unset = UNSET
        if _profile is not UNSET:
            profile = []
            for profile_item_data in _profile:

                def _parse_profile_item(data: object) -> WindComponents | WindSpeedDirection:
                    try:
                        if not isinstance(data, dict):
                            raise TypeError()
                        componentsschemas_wind_row_type_0 = WindComponents.from_dict(data)

                        return componentsschemas_wind_row_type_0
                    except (TypeError, ValueError, AttributeError, KeyError):
                        pass
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_wind_row_type_1 = WindSpeedDirection.from_dict(data)

                    return componentsschemas_wind_row_type_1

                profile_item = _parse_profile_item(profile_item_data)

                profile.append(profile_item)

        def _parse_sounding(data: object) -> None | Sounding | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                sounding_type_0 = Sounding.from_dict(data)

                return sounding_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Sounding | Unset, data)

        sounding = _parse_sounding(d.pop("sounding", UNSET))

        _beyond_data = d.pop("beyond_data", UNSET)
        beyond_data: BeyondData | Unset
        if isinstance(_beyond_data, Unset):
            beyond_data = UNSET
        else:
            beyond_data = BeyondData(_beyond_data)

        wind = cls(
            profile=profile,
            sounding=sounding,
            beyond_data=beyond_data,
        )

        return wind
