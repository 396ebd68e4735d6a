"""Contains all the data models used in inputs/outputs"""

from .aero import Aero
from .aero_derivatives import AeroDerivatives
from .aero_model import AeroModel
from .aero_model_kind import AeroModelKind
from .analysis_request import AnalysisRequest
from .analysis_response import AnalysisResponse
from .atmosphere_response import AtmosphereResponse
from .balloon import Balloon
from .beyond_data import BeyondData
from .binding_constraint import BindingConstraint
from .binding_limit import BindingLimit
from .candidate import Candidate
from .candidate_set import CandidateSet
from .closed_form_stability import ClosedFormStability
from .closed_trim import ClosedTrim
from .coefficients import Coefficients
from .constants import Constants
from .control import Control
from .control_mode import ControlMode
from .control_trim import ControlTrim
from .control_variable import ControlVariable
from .derivative_axes import DerivativeAxes
from .derivatives import Derivatives
from .diagnostics import Diagnostics
from .drift import Drift
from .dynamics import Dynamics
from .dynamics_diagnostics import DynamicsDiagnostics
from .dynamics_reason import DynamicsReason
from .energy_share import EnergyShare
from .estimate_response import EstimateResponse
from .failure import Failure
from .field_error import FieldError
from .flags import Flags
from .flow_condition import FlowCondition
from .flow_condition_controls_deg import FlowConditionControlsDeg
from .geometry import Geometry
from .geometry_airfoils import GeometryAirfoils
from .grid_axis import GridAxis
from .guidance import Guidance
from .gust_point import GustPoint
from .health import Health
from .held_wind import HeldWind
from .inertia_source_name import InertiaSourceName
from .inertia_tensor import InertiaTensor
from .inertia_used import InertiaUsed
from .mode import Mode
from .mode_component import ModeComponent
from .optimum import Optimum
from .parametric import Parametric
from .perturbation_spec import PerturbationSpec
from .perturbation_spec_states import PerturbationSpecStates
from .point_summary import PointSummary
from .polar import Polar
from .problem import Problem
from .reason import Reason
from .reference import Reference
from .residuals import Residuals
from .sail import Sail
from .sail_controls_deg import SailControlsDeg
from .section import Section
from .section_control import SectionControl
from .side import Side
from .simulate_request import SimulateRequest
from .simulate_response import SimulateResponse
from .simulation_format import SimulationFormat
from .simulation_sample import SimulationSample
from .solver import Solver
from .solver_report import SolverReport
from .sounding import Sounding
from .sounding_format import SoundingFormat
from .sounding_source import SoundingSource
from .spacing import Spacing
from .stability import Stability
from .state import State
from .stop_reason_name import StopReasonName
from .strip import Strip
from .surface import Surface
from .sweep_output import SweepOutput
from .sweep_request import SweepRequest
from .sweep_response import SweepResponse
from .sweep_result import SweepResult
from .sweep_result_coordinates import SweepResultCoordinates
from .tail import Tail
from .tether import Tether
from .tether_point import TetherPoint
from .tether_report import TetherReport
from .trim import Trim
from .vlm_request import VlmRequest
from .vlm_response import VlmResponse
from .warning import Warning_
from .wind import Wind
from .wind_components import WindComponents
from .wind_source import WindSource
from .wind_source_kind import WindSourceKind
from .wind_speed_direction import WindSpeedDirection
from .wing import Wing

__all__ = (
    "Aero",
    "AeroDerivatives",
    "AeroModel",
    "AeroModelKind",
    "AnalysisRequest",
    "AnalysisResponse",
    "AtmosphereResponse",
    "Balloon",
    "BeyondData",
    "BindingConstraint",
    "BindingLimit",
    "Candidate",
    "CandidateSet",
    "ClosedFormStability",
    "ClosedTrim",
    "Coefficients",
    "Constants",
    "Control",
    "ControlMode",
    "ControlTrim",
    "ControlVariable",
    "DerivativeAxes",
    "Derivatives",
    "Diagnostics",
    "Drift",
    "Dynamics",
    "DynamicsDiagnostics",
    "DynamicsReason",
    "EnergyShare",
    "EstimateResponse",
    "Failure",
    "FieldError",
    "Flags",
    "FlowCondition",
    "FlowConditionControlsDeg",
    "Geometry",
    "GeometryAirfoils",
    "GridAxis",
    "Guidance",
    "GustPoint",
    "Health",
    "HeldWind",
    "InertiaSourceName",
    "InertiaTensor",
    "InertiaUsed",
    "Mode",
    "ModeComponent",
    "Optimum",
    "Parametric",
    "PerturbationSpec",
    "PerturbationSpecStates",
    "PointSummary",
    "Polar",
    "Problem",
    "Reason",
    "Reference",
    "Residuals",
    "Sail",
    "SailControlsDeg",
    "Section",
    "SectionControl",
    "Side",
    "SimulateRequest",
    "SimulateResponse",
    "SimulationFormat",
    "SimulationSample",
    "Solver",
    "SolverReport",
    "Sounding",
    "SoundingFormat",
    "SoundingSource",
    "Spacing",
    "Stability",
    "State",
    "StopReasonName",
    "Strip",
    "Surface",
    "SweepOutput",
    "SweepRequest",
    "SweepResponse",
    "SweepResult",
    "SweepResultCoordinates",
    "Tail",
    "Tether",
    "TetherPoint",
    "TetherReport",
    "Trim",
    "VlmRequest",
    "VlmResponse",
    "Warning_",
    "Wind",
    "WindComponents",
    "WindSource",
    "WindSourceKind",
    "WindSpeedDirection",
    "Wing",
)
