from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.aero_model import AeroModel
    from ..models.balloon import Balloon
    from ..models.constants import Constants
    from ..models.control import Control
    from ..models.sail import Sail
    from ..models.solver import Solver
    from ..models.tether import Tether
    from ..models.wind import Wind


T = TypeVar("T", bound="AnalysisRequest")


@_attrs_define
class AnalysisRequest:
    """A design candidate to analyse.

    Attributes:
        sail (Sail): The sail: mass properties, attachment, geometry and limits.
        balloon (Balloon): The balloon: a constant-volume sphere. Give `mass_kg` or `float_altitude_m`,
            and `volume_m3` or `radius_m`.
        tether (Tether): The tether. With no mass and no diameter it is the thesis's straight,
            massless line; otherwise a steady cable with weight and drag in the local
            relative wind.
        wind (Wind): The wind: a table of rows, or a radiosonde sounding as its text (exactly one of the two).
        control (Control): The operating point the equilibrium holds.
        aero_model (AeroModel | None | Unset):
        constants (Constants | None | Unset):
        solver (None | Solver | Unset):
        dynamics (bool | Unset): Also linearize the motion of balloon + tether + sail about the equilibrium and report
            its modes (`dynamics` and `stability.dynamically_stable` in the answer); off by default.
    """

    sail: Sail
    balloon: Balloon
    tether: Tether
    wind: Wind
    control: Control
    aero_model: AeroModel | None | Unset = UNSET
    constants: Constants | None | Unset = UNSET
    solver: None | Solver | Unset = UNSET
    dynamics: bool | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.aero_model import AeroModel  # noqa: PLC0415
        from ..models.constants import Constants  # noqa: PLC0415
        from ..models.solver import Solver  # noqa: PLC0415

        sail = self.sail.to_dict()

        balloon = self.balloon.to_dict()

        tether = self.tether.to_dict()

        wind = self.wind.to_dict()

        control = self.control.to_dict()

        aero_model: dict[str, Any] | None | Unset
        if isinstance(self.aero_model, Unset):
            aero_model = UNSET
        elif isinstance(self.aero_model, AeroModel):
            aero_model = self.aero_model.to_dict()
        else:
            aero_model = self.aero_model

        constants: dict[str, Any] | None | Unset
        if isinstance(self.constants, Unset):
            constants = UNSET
        elif isinstance(self.constants, Constants):
            constants = self.constants.to_dict()
        else:
            constants = self.constants

        solver: dict[str, Any] | None | Unset
        if isinstance(self.solver, Unset):
            solver = UNSET
        elif isinstance(self.solver, Solver):
            solver = self.solver.to_dict()
        else:
            solver = self.solver

        dynamics = self.dynamics

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "sail": sail,
                "balloon": balloon,
                "tether": tether,
                "wind": wind,
                "control": control,
            }
        )
        if aero_model is not UNSET:
            field_dict["aero_model"] = aero_model
        if constants is not UNSET:
            field_dict["constants"] = constants
        if solver is not UNSET:
            field_dict["solver"] = solver
        if dynamics is not UNSET:
            field_dict["dynamics"] = dynamics

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.aero_model import AeroModel  # noqa: PLC0415
        from ..models.balloon import Balloon  # noqa: PLC0415
        from ..models.constants import Constants  # noqa: PLC0415
        from ..models.control import Control  # noqa: PLC0415
        from ..models.sail import Sail  # noqa: PLC0415
        from ..models.solver import Solver  # noqa: PLC0415
        from ..models.tether import Tether  # noqa: PLC0415
        from ..models.wind import Wind  # noqa: PLC0415

        d = dict(src_dict)
        sail = Sail.from_dict(d.pop("sail"))

        balloon = Balloon.from_dict(d.pop("balloon"))

        tether = Tether.from_dict(d.pop("tether"))

        wind = Wind.from_dict(d.pop("wind"))

        control = Control.from_dict(d.pop("control"))

        def _parse_aero_model(data: object) -> AeroModel | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                aero_model_type_0 = AeroModel.from_dict(data)

                return aero_model_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AeroModel | None | Unset, data)

        aero_model = _parse_aero_model(d.pop("aero_model", UNSET))

        def _parse_constants(data: object) -> Constants | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                constants_type_0 = Constants.from_dict(data)

                return constants_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Constants | None | Unset, data)

        constants = _parse_constants(d.pop("constants", UNSET))

        def _parse_solver(data: object) -> None | Solver | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                solver_type_0 = Solver.from_dict(data)

                return solver_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Solver | Unset, data)

        solver = _parse_solver(d.pop("solver", UNSET))

        dynamics = d.pop("dynamics", UNSET)

        analysis_request = cls(
            sail=sail,
            balloon=balloon,
            tether=tether,
            wind=wind,
            control=control,
            aero_model=aero_model,
            constants=constants,
            solver=solver,
            dynamics=dynamics,
        )

        return analysis_request
