from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.aero_model_kind import AeroModelKind
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.derivatives import Derivatives


T = TypeVar("T", bound="AeroModel")


@_attrs_define
class AeroModel:
    """The aerodynamic model.

    Attributes:
        model (AeroModelKind | Unset): Which aerodynamics the equilibrium uses.
        mach (float | None | Unset): Prandtl–Glauert Mach number of the lattice, in [0, 0.9) (default: an AVL file's
            header Mach, else 0).
        trailing_leg_forces (bool | Unset): `vlm` only: include the Kutta–Joukowski forces on each horseshoe's trailing
            legs over the surface, from the bound vortex to the trailing edge (AVL's `LTRFORCE`, its OPER option `T`). AVL
            3.52 starts with them off, AVL 3.40 and earlier on. They leave the lift, the Trefftz drag, Cm and the
            circulation unchanged and move the side force, roll and yaw moments in sideslip and with roll or yaw rates (on
            the reference sail CY_p by ×12, Cn_p by 0.6 %), so the lateral rate derivatives and the dynamics' lateral modes.
            Default false.
        derivatives (Derivatives | None | Unset):
        derivatives_avl_st (None | str | Unset): With `model: derivatives`, instead of `derivatives`: the text AVL's
            OPER command `ST` writes (its stability-derivative listing, stability axes), linearised about AVL's run; the
            moments are AVL's about its Xref, Yref, Zref (the geometry axes of `sail.center_of_mass_m`), and the elevator is
            the listing's control named `sail.elevator_control` (or its only control).
    """

    model: AeroModelKind | Unset = UNSET
    mach: float | None | Unset = UNSET
    trailing_leg_forces: bool | Unset = UNSET
    derivatives: Derivatives | None | Unset = UNSET
    derivatives_avl_st: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.derivatives import Derivatives  # noqa: PLC0415

        model: str | Unset = UNSET
        if not isinstance(self.model, Unset):
            model = self.model.value

        mach: float | None | Unset
        if isinstance(self.mach, Unset):
            mach = UNSET
        else:
            mach = self.mach

        trailing_leg_forces = self.trailing_leg_forces

        derivatives: dict[str, Any] | None | Unset
        if isinstance(self.derivatives, Unset):
            derivatives = UNSET
        elif isinstance(self.derivatives, Derivatives):
            derivatives = self.derivatives.to_dict()
        else:
            derivatives = self.derivatives

        derivatives_avl_st: None | str | Unset
        if isinstance(self.derivatives_avl_st, Unset):
            derivatives_avl_st = UNSET
        else:
            derivatives_avl_st = self.derivatives_avl_st

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if model is not UNSET:
            field_dict["model"] = model
        if mach is not UNSET:
            field_dict["mach"] = mach
        if trailing_leg_forces is not UNSET:
            field_dict["trailing_leg_forces"] = trailing_leg_forces
        if derivatives is not UNSET:
            field_dict["derivatives"] = derivatives
        if derivatives_avl_st is not UNSET:
            field_dict["derivatives_avl_st"] = derivatives_avl_st

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.derivatives import Derivatives  # noqa: PLC0415

        d = dict(src_dict)
        _model = d.pop("model", UNSET)
        model: AeroModelKind | Unset
        if isinstance(_model, Unset):
            model = UNSET
        else:
            model = AeroModelKind(_model)

        def _parse_mach(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        mach = _parse_mach(d.pop("mach", UNSET))

        trailing_leg_forces = d.pop("trailing_leg_forces", UNSET)

        def _parse_derivatives(data: object) -> Derivatives | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                derivatives_type_0 = Derivatives.from_dict(data)

                return derivatives_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Derivatives | None | Unset, data)

        derivatives = _parse_derivatives(d.pop("derivatives", UNSET))

        def _parse_derivatives_avl_st(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        derivatives_avl_st = _parse_derivatives_avl_st(d.pop("derivatives_avl_st", UNSET))

        aero_model = cls(
            model=model,
            mach=mach,
            trailing_leg_forces=trailing_leg_forces,
            derivatives=derivatives,
            derivatives_avl_st=derivatives_avl_st,
        )

        return aero_model
