"""The generated Python client (clients/python) against a live sailtrim.

Run by .ci/contract: `python smoke.py BASE_URL EXPECTED.json`, where
EXPECTED.json is `sailtrim analyze` (JSON) of the same binary (the reference
analysis through the CLI, with no HTTP or client in between). Does what a
mission-planning backend does: fetch the reference design, analyse it, sweep
it, simulate it, and read a refused request as an RFC 9457 problem. Exits
non-zero on the first surprise.
"""

import json
import math
import sys

from sailtrim_client import Client
from sailtrim_client.api.analysis import analyze, simulate, sweep
from sailtrim_client.api.reference import reference_example
from sailtrim_client.models import (
    AnalysisResponse,
    GridAxis,
    PerturbationSpec,
    Problem,
    SimulateRequest,
    SimulateResponse,
    SweepOutput,
    SweepRequest,
    SweepResponse,
)


def check(condition: bool, what: str) -> None:
    if not condition:
        sys.exit(f"python client: {what}")


def main() -> None:
    base_url, expected_path = sys.argv[1], sys.argv[2]
    with open(expected_path, encoding="utf-8") as f:
        expected = json.load(f)
    client = Client(base_url=base_url, raise_on_unexpected_status=True, timeout=60.0)

    # The reference analysis: the same equilibrium as the CLI's.
    request = reference_example.sync(client=client)
    check(request is not None, "no reference request")
    result = analyze.sync(client=client, body=request)
    check(isinstance(result, AnalysisResponse), f"analyze answered {result!r}")
    force = result.guidance.cross_wind_force_n
    want = expected["guidance"]["cross_wind_force_n"]
    check(
        math.isclose(force, want, rel_tol=1e-12),
        f"cross-wind force {force} N, the CLI's {want} N",
    )
    print(f"analyze: cross-wind force {force:.3f} N, tension {result.guidance.tether_tension_n:.1f} N")

    # A short sweep: the commanded CL at three values, one summary each.
    body = SweepRequest(
        base=request,
        grid=[GridAxis(pointer="/control/value", values=[0.4, 0.6, 0.8])],
        output=SweepOutput.SUMMARY,
    )
    swept = sweep.sync(client=client, body=body)
    check(isinstance(swept, SweepResponse), f"sweep answered {swept!r}")
    check(swept.points == 3 and swept.succeeded == 3, f"sweep: {swept.succeeded}/{swept.points}")
    forces = [r.summary.cross_wind_force_n for r in swept.results]
    check(
        math.isclose(forces[2], want, rel_tol=1e-9),
        f"the sweep's CL = 0.8 point ({forces[2]} N) is not the reference ({want} N)",
    )
    print("sweep: cross-wind force at CL 0.4, 0.6, 0.8: " + ", ".join(f"{f:.3f}" for f in forces) + " N")

    # Simulate: a small push along the first mode, two seconds.
    motion = SimulateRequest(
        analysis=request,
        perturbation=PerturbationSpec(mode=0, amplitude_deg=0.1),
        duration_s=2.0,
        time_step_s=0.01,
        output_interval_s=0.5,
    )
    simulated = simulate.sync(client=client, body=motion)
    check(isinstance(simulated, SimulateResponse), f"simulate answered {simulated!r}")
    times = [s.time_s for s in simulated.samples]
    check(times[0] == 0.0 and math.isclose(times[-1], 2.0), f"sample times {times}")
    check(all(math.isfinite(s.tension_n) for s in simulated.samples), "a non-finite tension")
    print(f"simulate: {len(times)} samples, {simulated.steps} steps, states {len(simulated.state_names)}")

    # A refusal read as a problem: a negative tether length.
    bad = request.to_dict()
    bad["tether"]["length_m"] = -1.0
    refused = analyze.sync_detailed(client=client, body=type(request).from_dict(bad))
    problem = refused.parsed
    check(refused.status_code == 422, f"status {refused.status_code}")
    check(isinstance(problem, Problem), f"the 422 is {problem!r}")
    check(problem.status == 422 and problem.type_.endswith("/invalid-request"), f"problem {problem.to_dict()}")
    pointers = [e.pointer for e in problem.errors]
    check("/tether/length_m" in pointers, f"pointers {pointers}")
    print(f"422: {problem.title}: {problem.errors[0].pointer}: {problem.errors[0].message}")


if __name__ == "__main__":
    main()
