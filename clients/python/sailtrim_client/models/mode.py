from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.energy_share import EnergyShare
    from ..models.mode_component import ModeComponent


T = TypeVar("T", bound="Mode")


@_attrs_define
class Mode:
    """One mode of the linearized motion about the trim (a complex pair once, with positive frequency).

    Attributes:
        index (int): Position in `modes` (the index `/v1/simulate` perturbs along).
        name (str): A plain name from the dominant motion, e.g. "pendulum along the wind", "sail pitch", "roll–yaw".
        eigenvalue_per_s (list[float]): σ + iω as [σ, ω], 1/s.
        oscillatory (bool): ω ≠ 0.
        damping_ratio (float): −σ/|λ| (1 for a decaying real mode, negative when it grows).
        natural_frequency_rad_s (float): |λ|, rad/s.
        neutral (bool): |λ| ≤ 1e-9·max|λ|: a conserved quantity or a free rotation, left out of the stability verdict.
        components (list[ModeComponent]): Up to five largest displacement components (≥ 0.05 of the largest).
        energy_shares (list[EnergyShare]): The mode's kinetic energy by kind of motion.
        period_s (float | None | Unset): 2π/ω, s (null for a real mode).
        time_to_half_s (float | None | Unset): ln 2/(−σ), s, when the mode decays (else null).
        time_to_double_s (float | None | Unset): ln 2/σ, s, when the mode grows (else null).
    """

    index: int
    name: str
    eigenvalue_per_s: list[float]
    oscillatory: bool
    damping_ratio: float
    natural_frequency_rad_s: float
    neutral: bool
    components: list[ModeComponent]
    energy_shares: list[EnergyShare]
    period_s: float | None | Unset = UNSET
    time_to_half_s: float | None | Unset = UNSET
    time_to_double_s: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        index = self.index

        name = self.name

        eigenvalue_per_s = self.eigenvalue_per_s

        oscillatory = self.oscillatory

        damping_ratio = self.damping_ratio

        natural_frequency_rad_s = self.natural_frequency_rad_s

        neutral = self.neutral

        components = []
        for components_item_data in self.components:
            components_item = components_item_data.to_dict()
            components.append(components_item)

        energy_shares = []
        for energy_shares_item_data in self.energy_shares:
            energy_shares_item = energy_shares_item_data.to_dict()
            energy_shares.append(energy_shares_item)

        period_s: float | None | Unset
        if isinstance(self.period_s, Unset):
            period_s = UNSET
        else:
            period_s = self.period_s

        time_to_half_s: float | None | Unset
        if isinstance(self.time_to_half_s, Unset):
            time_to_half_s = UNSET
        else:
            time_to_half_s = self.time_to_half_s

        time_to_double_s: float | None | Unset
        if isinstance(self.time_to_double_s, Unset):
            time_to_double_s = UNSET
        else:
            time_to_double_s = self.time_to_double_s

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "index": index,
                "name": name,
                "eigenvalue_per_s": eigenvalue_per_s,
                "oscillatory": oscillatory,
                "damping_ratio": damping_ratio,
                "natural_frequency_rad_s": natural_frequency_rad_s,
                "neutral": neutral,
                "components": components,
                "energy_shares": energy_shares,
            }
        )
        if period_s is not UNSET:
            field_dict["period_s"] = period_s
        if time_to_half_s is not UNSET:
            field_dict["time_to_half_s"] = time_to_half_s
        if time_to_double_s is not UNSET:
            field_dict["time_to_double_s"] = time_to_double_s

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.energy_share import EnergyShare  # noqa: PLC0415
        from ..models.mode_component import ModeComponent  # noqa: PLC0415

        d = dict(src_dict)
        index = d.pop("index")

        name = d.pop("name")

        eigenvalue_per_s = cast(list[float], d.pop("eigenvalue_per_s"))

        oscillatory = d.pop("oscillatory")

        damping_ratio = d.pop("damping_ratio")

        natural_frequency_rad_s = d.pop("natural_frequency_rad_s")

        neutral = d.pop("neutral")

        components = []
        _components = d.pop("components")
        for components_item_data in _components:
            components_item = ModeComponent.from_dict(components_item_data)

            components.append(components_item)

        energy_shares = []
        _energy_shares = d.pop("energy_shares")
        for energy_shares_item_data in _energy_shares:
            energy_shares_item = EnergyShare.from_dict(energy_shares_item_data)

            energy_shares.append(energy_shares_item)

        def _parse_period_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        period_s = _parse_period_s(d.pop("period_s", UNSET))

        def _parse_time_to_half_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        time_to_half_s = _parse_time_to_half_s(d.pop("time_to_half_s", UNSET))

        def _parse_time_to_double_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        time_to_double_s = _parse_time_to_double_s(d.pop("time_to_double_s", UNSET))

        mode = cls(
            index=index,
            name=name,
            eigenvalue_per_s=eigenvalue_per_s,
            oscillatory=oscillatory,
            damping_ratio=damping_ratio,
            natural_frequency_rad_s=natural_frequency_rad_s,
            neutral=neutral,
            components=components,
            energy_shares=energy_shares,
            period_s=period_s,
            time_to_half_s=time_to_half_s,
            time_to_double_s=time_to_double_s,
        )

        mode.additional_properties = d
        return mode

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
