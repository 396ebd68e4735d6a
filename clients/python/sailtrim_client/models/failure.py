from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.diagnostics import Diagnostics
    from ..models.dynamics_diagnostics import DynamicsDiagnostics
    from ..models.field_error import FieldError


T = TypeVar("T", bound="Failure")


@_attrs_define
class Failure:
    """A failed request or sweep point: what kind, in words, each offending
    field (invalid requests) and the diagnostics (no equilibrium).

        Attributes:
            type_ (str): A URI reference naming the kind of problem, relative to the service (`/problems/…`).
            title (str): The kind of problem, in words.
            detail (str): What happened, for a person.
            errors (list[FieldError] | Unset): For invalid requests: each offending field by JSON pointer, with what was
                expected.
            diagnostics (Diagnostics | None | Unset):
            no_dynamics (DynamicsDiagnostics | None | Unset):
    """

    type_: str
    title: str
    detail: str
    errors: list[FieldError] | Unset = UNSET
    diagnostics: Diagnostics | None | Unset = UNSET
    no_dynamics: DynamicsDiagnostics | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.diagnostics import Diagnostics  # noqa: PLC0415
        from ..models.dynamics_diagnostics import DynamicsDiagnostics  # noqa: PLC0415

        type_ = self.type_

        title = self.title

        detail = self.detail

        errors: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.errors, Unset):
            errors = []
            for errors_item_data in self.errors:
                errors_item = errors_item_data.to_dict()
                errors.append(errors_item)

        diagnostics: dict[str, Any] | None | Unset
        if isinstance(self.diagnostics, Unset):
            diagnostics = UNSET
        elif isinstance(self.diagnostics, Diagnostics):
            diagnostics = self.diagnostics.to_dict()
        else:
            diagnostics = self.diagnostics

        no_dynamics: dict[str, Any] | None | Unset
        if isinstance(self.no_dynamics, Unset):
            no_dynamics = UNSET
        elif isinstance(self.no_dynamics, DynamicsDiagnostics):
            no_dynamics = self.no_dynamics.to_dict()
        else:
            no_dynamics = self.no_dynamics

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "type": type_,
                "title": title,
                "detail": detail,
            }
        )
        if errors is not UNSET:
            field_dict["errors"] = errors
        if diagnostics is not UNSET:
            field_dict["diagnostics"] = diagnostics
        if no_dynamics is not UNSET:
            field_dict["no_dynamics"] = no_dynamics

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.diagnostics import Diagnostics  # noqa: PLC0415
        from ..models.dynamics_diagnostics import DynamicsDiagnostics  # noqa: PLC0415
        from ..models.field_error import FieldError  # noqa: PLC0415

        d = dict(src_dict)
        type_ = d.pop("type")

        title = d.pop("title")

        detail = d.pop("detail")

        _errors = d.pop("errors", UNSET)
        errors: list[FieldError] | Unset = UNSET
        if _errors is not UNSET:
            errors = []
            for errors_item_data in _errors:
                errors_item = FieldError.from_dict(errors_item_data)

                errors.append(errors_item)

        def _parse_diagnostics(data: object) -> Diagnostics | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                diagnostics_type_0 = Diagnostics.from_dict(data)

                return diagnostics_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Diagnostics | None | Unset, data)

        diagnostics = _parse_diagnostics(d.pop("diagnostics", UNSET))

        def _parse_no_dynamics(data: object) -> DynamicsDiagnostics | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                no_dynamics_type_0 = DynamicsDiagnostics.from_dict(data)

                return no_dynamics_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DynamicsDiagnostics | None | Unset, data)

        no_dynamics = _parse_no_dynamics(d.pop("no_dynamics", UNSET))

        failure = cls(
            type_=type_,
            title=title,
            detail=detail,
            errors=errors,
            diagnostics=diagnostics,
            no_dynamics=no_dynamics,
        )

        failure.additional_properties = d
        return failure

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
