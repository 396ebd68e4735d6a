from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.wind_components import WindComponents
    from ..models.wind_speed_direction import WindSpeedDirection


T = TypeVar("T", bound="Wind")


@_attrs_define
class Wind:
    """The wind table.

    Attributes:
        profile (list[WindComponents | WindSpeedDirection]): Rows in strictly increasing altitude; linear between rows,
            held outside the table.
    """

    profile: list[WindComponents | WindSpeedDirection]

    def to_dict(self) -> dict[str, Any]:
        from ..models.wind_components import WindComponents  # noqa: PLC0415

        profile = []
        for profile_item_data in self.profile:
            profile_item: dict[str, Any]
            if isinstance(profile_item_data, WindComponents):
                profile_item = profile_item_data.to_dict()
            else:
                profile_item = profile_item_data.to_dict()

            profile.append(profile_item)

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "profile": profile,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.wind_components import WindComponents  # noqa: PLC0415
        from ..models.wind_speed_direction import WindSpeedDirection  # noqa: PLC0415

        d = dict(src_dict)
        profile = []
        _profile = d.pop("profile")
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

        wind = cls(
            profile=profile,
        )

        return wind
