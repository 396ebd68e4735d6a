from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.aero import Aero
    from ..models.drift import Drift
    from ..models.dynamics import Dynamics
    from ..models.flags import Flags
    from ..models.guidance import Guidance
    from ..models.optimum import Optimum
    from ..models.solver_report import SolverReport
    from ..models.stability import Stability
    from ..models.state import State
    from ..models.tether_report import TetherReport
    from ..models.trim import Trim
    from ..models.warning import Warning_
    from ..models.wind_source import WindSource


T = TypeVar("T", bound="AnalysisResponse")


@_attrs_define
class AnalysisResponse:
    """The analysis of one candidate.

    Attributes:
        trim (Trim): Trim of the sail.
        guidance (Guidance): What the sail does for the balloon.
        drift (Drift): The balloon's motion.
        stability (Stability): Static stability at the equilibrium.
        state (State): Where everything is, and the air there.
        aero (Aero): The aerodynamics at the trim.
        flags (Flags): Feasibility flags.
        solver (SolverReport): How the solve went.
        tether (None | TetherReport | Unset):
        optimum (None | Optimum | Unset):
        dynamics (Dynamics | None | Unset):
        warnings (list[Warning_] | Unset): What the request was accepted with but is approximated (e.g. an AVL BODY,
            modelled as AVL's slender body, or the linearisation of an AVL ST listing), in input order; empty when nothing
            is.
        wind_source (None | Unset | WindSource):
    """

    trim: Trim
    guidance: Guidance
    drift: Drift
    stability: Stability
    state: State
    aero: Aero
    flags: Flags
    solver: SolverReport
    tether: None | TetherReport | Unset = UNSET
    optimum: None | Optimum | Unset = UNSET
    dynamics: Dynamics | None | Unset = UNSET
    warnings: list[Warning_] | Unset = UNSET
    wind_source: None | Unset | WindSource = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.dynamics import Dynamics  # noqa: PLC0415
        from ..models.optimum import Optimum  # noqa: PLC0415
        from ..models.tether_report import TetherReport  # noqa: PLC0415
        from ..models.wind_source import WindSource  # noqa: PLC0415

        trim = self.trim.to_dict()

        guidance = self.guidance.to_dict()

        drift = self.drift.to_dict()

        stability = self.stability.to_dict()

        state = self.state.to_dict()

        aero = self.aero.to_dict()

        flags = self.flags.to_dict()

        solver = self.solver.to_dict()

        tether: dict[str, Any] | None | Unset
        if isinstance(self.tether, Unset):
            tether = UNSET
        elif isinstance(self.tether, TetherReport):
            tether = self.tether.to_dict()
        else:
            tether = self.tether

        optimum: dict[str, Any] | None | Unset
        if isinstance(self.optimum, Unset):
            optimum = UNSET
        elif isinstance(self.optimum, Optimum):
            optimum = self.optimum.to_dict()
        else:
            optimum = self.optimum

        dynamics: dict[str, Any] | None | Unset
        if isinstance(self.dynamics, Unset):
            dynamics = UNSET
        elif isinstance(self.dynamics, Dynamics):
            dynamics = self.dynamics.to_dict()
        else:
            dynamics = self.dynamics

        warnings: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.warnings, Unset):
            warnings = []
            for warnings_item_data in self.warnings:
                warnings_item = warnings_item_data.to_dict()
                warnings.append(warnings_item)

        wind_source: dict[str, Any] | None | Unset
        if isinstance(self.wind_source, Unset):
            wind_source = UNSET
        elif isinstance(self.wind_source, WindSource):
            wind_source = self.wind_source.to_dict()
        else:
            wind_source = self.wind_source

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "trim": trim,
                "guidance": guidance,
                "drift": drift,
                "stability": stability,
                "state": state,
                "aero": aero,
                "flags": flags,
                "solver": solver,
            }
        )
        if tether is not UNSET:
            field_dict["tether"] = tether
        if optimum is not UNSET:
            field_dict["optimum"] = optimum
        if dynamics is not UNSET:
            field_dict["dynamics"] = dynamics
        if warnings is not UNSET:
            field_dict["warnings"] = warnings
        if wind_source is not UNSET:
            field_dict["wind_source"] = wind_source

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.aero import Aero  # noqa: PLC0415
        from ..models.drift import Drift  # noqa: PLC0415
        from ..models.dynamics import Dynamics  # noqa: PLC0415
        from ..models.flags import Flags  # noqa: PLC0415
        from ..models.guidance import Guidance  # noqa: PLC0415
        from ..models.optimum import Optimum  # noqa: PLC0415
        from ..models.solver_report import SolverReport  # noqa: PLC0415
        from ..models.stability import Stability  # noqa: PLC0415
        from ..models.state import State  # noqa: PLC0415
        from ..models.tether_report import TetherReport  # noqa: PLC0415
        from ..models.trim import Trim  # noqa: PLC0415
        from ..models.warning import Warning_  # noqa: PLC0415
        from ..models.wind_source import WindSource  # noqa: PLC0415

        d = dict(src_dict)
        trim = Trim.from_dict(d.pop("trim"))

        guidance = Guidance.from_dict(d.pop("guidance"))

        drift = Drift.from_dict(d.pop("drift"))

        stability = Stability.from_dict(d.pop("stability"))

        state = State.from_dict(d.pop("state"))

        aero = Aero.from_dict(d.pop("aero"))

        flags = Flags.from_dict(d.pop("flags"))

        solver = SolverReport.from_dict(d.pop("solver"))

        def _parse_tether(data: object) -> None | TetherReport | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                tether_type_0 = TetherReport.from_dict(data)

                return tether_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TetherReport | Unset, data)

        tether = _parse_tether(d.pop("tether", UNSET))

        def _parse_optimum(data: object) -> None | Optimum | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                optimum_type_0 = Optimum.from_dict(data)

                return optimum_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Optimum | Unset, data)

        optimum = _parse_optimum(d.pop("optimum", UNSET))

        def _parse_dynamics(data: object) -> Dynamics | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                dynamics_type_0 = Dynamics.from_dict(data)

                return dynamics_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Dynamics | None | Unset, data)

        dynamics = _parse_dynamics(d.pop("dynamics", UNSET))

        _warnings = d.pop("warnings", UNSET)
        warnings: list[Warning_] | Unset = UNSET
        if _warnings is not UNSET:
            warnings = []
            for warnings_item_data in _warnings:
                warnings_item = Warning_.from_dict(warnings_item_data)

                warnings.append(warnings_item)

        def _parse_wind_source(data: object) -> None | Unset | WindSource:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                wind_source_type_0 = WindSource.from_dict(data)

                return wind_source_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | WindSource, data)

        wind_source = _parse_wind_source(d.pop("wind_source", UNSET))

        analysis_response = cls(
            trim=trim,
            guidance=guidance,
            drift=drift,
            stability=stability,
            state=state,
            aero=aero,
            flags=flags,
            solver=solver,
            tether=tether,
            optimum=optimum,
            dynamics=dynamics,
            warnings=warnings,
            wind_source=wind_source,
        )

        analysis_response.additional_properties = d
        return analysis_response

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
