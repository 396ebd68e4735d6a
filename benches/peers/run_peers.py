#!/usr/bin/env python3
"""Peer timings for the sailtrim VLM: AVL 3.52 (via optvl) and OpenBLAS LU.

Usage (from anywhere; ~1 minute on the 2-core dev machine):

    pip install -r benches/peers/requirements.txt
    python3 benches/peers/run_peers.py            # writes benches/peers/peer_timings.json
    python3 benches/peers/run_peers.py --quick    # fewer repetitions (smoke test)

(a) AVL: rectangular flat wing, AR 6, chord 1, one surface tip to tip (no
    YDUPLICATE), cosine/cosine spacing, at 20x8 = 160, 60x16 = 960 and
    120x24 = 2880 panels; alpha = 5 deg; a full run (AIC build, LU, unit
    solutions, forces and the stability derivatives, which optvl computes in
    every run).  The Fortran-side split comes from optvl's own `timing=True`
    instrumentation (Fortran cpu_time), captured from file descriptor 1.
    With --sailtrim BIN (default: target/release/sailtrim when it exists),
    the same .avl file is also run as a whole `sailtrim vlm --avl FILE
    --alpha-deg 5` process (start, parse, mesh, factor, loads and
    derivatives, JSON out) after every AVL repetition, so that both are timed
    side by side in one run and their ratio is not skewed by other load.
(b) scipy.linalg.lu_factor (LAPACK dgetrf from the OpenBLAS that numpy/scipy
    ship) on a random well-conditioned N x N matrix, N = 160, 960, 2880, with
    threadpoolctl limiting BLAS to 1 thread.  It runs in a child process whose
    environment has OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE removed (both are
    read when OpenBLAS loads), so OpenBLAS picks its kernel for the real CPU;
    the kernel it chose is reported from threadpoolctl.
"""

import os
import resource

# gfortran buffers unit 6 when it is not a terminal; make it unbuffered so the
# timing lines can be captured per run.  Must be set before libgfortran loads.
os.environ.setdefault("GFORTRAN_UNBUFFERED_PRECONNECTED", "y")

import argparse
import datetime
import importlib.metadata as md
import json
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
OUT = os.path.join(HERE, "peer_timings.json")

# (spanwise, chordwise) panels on the whole (tip-to-tip) wing
LATTICES = [(20, 8), (60, 16), (120, 24)]
LU_SIZES = [160, 960, 2880]

# repetitions (full / --quick)
AVL_REPS = {160: (21, 5), 960: (9, 3), 2880: (5, 2)}
LU_REPS = {160: (201, 21), 960: (31, 5), 2880: (7, 3)}

BLAS_ENV_VARS = ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")


# --------------------------------------------------------------------------- machine
def machine_info():
    model = None
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    try:
        nproc = int(subprocess.run(["nproc"], capture_output=True, text=True, check=True).stdout)
    except Exception:
        nproc = len(os.sched_getaffinity(0))
    mem_kb = None
    try:
        with open("/proc/meminfo") as fh:
            for line in fh:
                if line.startswith("MemTotal:"):
                    mem_kb = int(line.split()[1])
    except OSError:
        pass
    return {
        "nproc": nproc,
        "cpu_model": model,
        "mem_total_gib": round(mem_kb / 2**20, 1) if mem_kb else None,
        "platform": platform.platform(),
        "python": platform.python_version(),
    }


def versions():
    out = {}
    for p in ("optvl", "numpy", "scipy", "threadpoolctl"):
        try:
            out[p] = md.version(p)
        except md.PackageNotFoundError:
            out[p] = None
    return out


# --------------------------------------------------------------------------- AVL
def rect_avl(nspan, nchord):
    return f"""rect_ar6_{nspan}x{nchord}
#Mach
0.0
#IYsym IZsym Zsym
0 0 0.0
#Sref Cref Bref
6.0 1.0 6.0
#Xref Yref Zref
0.25 0.0 0.0
SURFACE
Wing
#Nchordwise Cspace Nspanwise Sspace
{nchord} 1.0 {nspan} 1.0
SECTION
#Xle Yle Zle Chord Ainc
0.0 -3.0 0.0 1.0 0.0
SECTION
0.0 3.0 0.0 1.0 0.0
"""


def captured_fd1(fn):
    """Run fn() with file descriptor 1 redirected; return (result, wall_s, text)."""
    sys.stdout.flush()
    saved = os.dup(1)
    with tempfile.TemporaryFile(mode="w+b") as tf:
        os.dup2(tf.fileno(), 1)
        try:
            t0 = time.perf_counter()
            res = fn()
            wall = time.perf_counter() - t0
        finally:
            sys.stdout.flush()
            os.dup2(saved, 1)
            os.close(saved)
        tf.seek(0)
        text = tf.read().decode(errors="replace")
    return res, wall, text


# optvl's Fortran timing labels -> our names.  NB: the first "LUDCMP" line,
# printed inside SETUP, actually times build_AIC (the AIC assembly); the LU of
# the AIC is the "factorize" line.  Lines with a leading iteration number come
# from the (here single) Newton iteration on the operating variables.
_LABELS = {
    "LUDCMP": "aic_build",
    "s+doub": "body_source_doublet",
    "bo vel mat": "bound_vortex_velocity_matrix",
    "SETUP": "setup_total",
    "factorize": "aic_lu_factor",
    "GUCALC": "unit_rhs_back_substitutions",
    "VINFAB": "vinfab",
    "GDCALC": "gdcalc",
    "GAMSUM": "gamsum",
    "VELSUM": "velsum",
    "AERO": "aero_forces_and_stability_derivs",
    "BAKSUB": "baksub",
    "other1": "gamsum",
    "other2": "aero_forces_and_stability_derivs",
    "TOTAL": "total",
}
_NEWTON_LABELS = {"LUDCMP": "small_system_lu", "BAKSUB": "small_system_baksub"}
_LINE = re.compile(r"^\s*(\d+)?\s+(.+?) time:\s*([-+0-9.EeDd]+)\s*$")


def parse_avl_timing(text):
    out = {}
    for line in text.splitlines():
        m = _LINE.match(line)
        if not m:
            continue
        it, label, val = m.groups()
        label = label.strip()
        if it:
            # Newton step: LUDCMP/BAKSUB here act on the small (5 + controls)
            # system of operating variables, not on the AIC
            name = "newton_" + _NEWTON_LABELS.get(label, _LABELS.get(label, label))
        else:
            name = _LABELS.get(label, label)
        out[name] = out.get(name, 0.0) + float(val.replace("D", "E").replace("d", "e"))
    return out


def sailtrim_run(binary, path):
    """One whole `sailtrim vlm` process on an .avl file: (wall s, cpu s, CL)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run([binary, "vlm", "--avl", path, "--alpha-deg", "5"],
                       capture_output=True, text=True, check=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, float(json.loads(p.stdout)["coefficients"]["CL"])


def avl_bench(quick, sailtrim):
    import optvl

    results = []
    tmp = tempfile.mkdtemp(prefix="sailtrim_peer_avl_")
    try:
        for nspan, nchord in LATTICES:
            n = nspan * nchord
            reps = AVL_REPS[n][1 if quick else 0]
            path = os.path.join(tmp, f"rect_{nspan}x{nchord}.avl")
            with open(path, "w") as fh:
                fh.write(rect_avl(nspan, nchord))

            # geometry load + lattice generation (new solver each time)
            loads = []
            for _ in range(3):
                t0 = time.perf_counter()
                s = optvl.OVLSolver(geo_file=path, timing=False)
                loads.append(time.perf_counter() - t0)
                del s

            s, _, _ = captured_fd1(lambda: optvl.OVLSolver(geo_file=path, timing=True))
            assert s.get_mesh_size() == n, (s.get_mesh_size(), n)
            s.set_variable("alpha", 5.0)
            s.set_variable("beta", 0.0)

            def one_run():
                s.execute_run()
                return s.get_total_forces(), s.get_stab_derivs()

            walls, splits = [], []
            st_walls, st_cpus, st_cl = [], [], None
            cold = None
            for k in range(reps + 1):
                if k > 0:
                    # force the full computation again: AIC (re)factorisation,
                    # bound-vortex velocity matrix, body matrices, solution
                    for flag in ("LAIC", "LSRD", "LVEL", "LSOL", "LSEN"):
                        s.set_avl_fort_arr("CASE_L", flag, False)
                (tot, der), wall, text = captured_fd1(one_run)
                if k == 0:
                    cold = {"wall_s": wall, "fortran_cpu_s": parse_avl_timing(text)}
                else:
                    walls.append(wall)
                    splits.append(parse_avl_timing(text))
                if sailtrim:
                    st_wall, st_cpu, st_cl = sailtrim_run(sailtrim, path)
                    if k > 0:  # the first process is a warm-up (page cache)
                        st_walls.append(st_wall)
                        st_cpus.append(st_cpu)

            keys = sorted({k for d in splits for k in d})
            split_med = {k: statistics.median(d.get(k, 0.0) for d in splits) for k in keys}
            setup = split_med.get("setup_total", 0.0) + split_med.get("aic_lu_factor", 0.0)
            side_by_side = None
            if st_walls:
                side_by_side = {
                    "command": f"{os.path.relpath(sailtrim, REPO)} vlm --avl FILE --alpha-deg 5",
                    "process_wall_s_median": statistics.median(st_walls),
                    "process_wall_s_all": st_walls,
                    "process_cpu_s_median": statistics.median(st_cpus),
                    "check_CL": st_cl,
                    "avl_over_sailtrim_wall": statistics.median(walls) / statistics.median(st_walls),
                }
                print(f"sailtrim {n:5d} panels: process {statistics.median(st_walls):.4f} s wall, "
                      f"{statistics.median(st_cpus):.4f} s cpu; AVL / sailtrim = "
                      f"{side_by_side['avl_over_sailtrim_wall']:.1f}", file=sys.stderr)
            results.append({
                "sailtrim_whole_process": side_by_side,
                "panels": n,
                "lattice_spanwise_x_chordwise": [nspan, nchord],
                "alpha_deg": 5.0,
                "repetitions": reps,
                "run_wall_s_median": statistics.median(walls),
                "run_wall_s_min": min(walls),
                "run_wall_s_all": walls,
                "load_geometry_wall_s_median": statistics.median(loads),
                "first_run_on_fresh_solver": cold,
                "fortran_cpu_s_median": split_med,
                "setup_cpu_s_median": setup,
                "solve_cpu_s_median": split_med.get("total", 0.0) - setup,
                "check_CL": float(tot["CL"]),
                "check_CDff": float(tot["CDff"]),
                "check_CL_alpha": float(der["dCL/dalpha"]),
            })
            print(f"AVL {n:5d} panels: run {statistics.median(walls):.4f} s (median of {reps}), "
                  f"LU {split_med.get('aic_lu_factor', 0):.4f} s, CL {float(tot['CL']):.5f}",
                  file=sys.stderr)
            del s
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return results


# --------------------------------------------------------------------------- LU
def lu_worker(quick):
    """Runs in the child process (clean OpenBLAS environment)."""
    import numpy as np
    import scipy.linalg as sla
    from threadpoolctl import threadpool_info, threadpool_limits

    out = {"env": {v: os.environ.get(v) for v in BLAS_ENV_VARS}, "sizes": []}
    rng = np.random.default_rng(20240601)
    with threadpool_limits(limits=1, user_api="blas"):
        out["threadpool_info"] = [
            {k: d.get(k) for k in ("user_api", "internal_api", "prefix", "version",
                                   "architecture", "threading_layer", "num_threads", "filepath")}
            for d in threadpool_info()
        ]
        for n in LU_SIZES:
            reps = LU_REPS[n][1 if quick else 0]
            # G/sqrt(n) has spectral norm ~2, so A = G/sqrt(n) + 3 I has
            # singular values roughly in [1, 5]: well conditioned.
            a = rng.standard_normal((n, n)) / np.sqrt(n) + 3.0 * np.eye(n)
            a = np.asfortranarray(a)
            cond = float(np.linalg.cond(a)) if n <= 1000 else None
            times = []
            for k in range(reps + 1):
                b = a.copy(order="F")
                t0 = time.perf_counter()
                lu, piv = sla.lu_factor(b, overwrite_a=True, check_finite=False)
                dt = time.perf_counter() - t0
                if k > 0:  # first call is a warm-up
                    times.append(dt)
            # residual check of the factorisation
            x = sla.lu_solve((lu, piv), np.ones(n))
            res = float(np.linalg.norm(a @ x - 1.0) / np.sqrt(n))
            med = statistics.median(times)
            out["sizes"].append({
                "n": n,
                "repetitions": reps,
                "lu_factor_s_median": med,
                "lu_factor_s_min": min(times),
                "gflops_median": (2.0 / 3.0) * n**3 / med / 1e9,
                "cond_2": cond,
                "solve_residual_rms": res,
            })
    json.dump(out, sys.stdout)


def lu_bench(quick):
    env = {k: v for k, v in os.environ.items() if k not in BLAS_ENV_VARS}
    cmd = [sys.executable, os.path.abspath(__file__), "--lu-worker"] + (["--quick"] if quick else [])
    p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        sys.stderr.write(p.stderr)
        raise RuntimeError("LU worker failed")
    res = json.loads(p.stdout)
    res["parent_env_had"] = {v: os.environ.get(v) for v in BLAS_ENV_VARS}
    for s in res["sizes"]:
        print(f"OpenBLAS LU N={s['n']:5d}: {s['lu_factor_s_median']*1e3:.2f} ms "
              f"(median of {s['repetitions']}, {s['gflops_median']:.1f} GFLOP/s)", file=sys.stderr)
    return res


# --------------------------------------------------------------------------- main
def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer repetitions")
    ap.add_argument("--lu-worker", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--out", default=OUT)
    default_bin = os.path.join(REPO, "target", "release", "sailtrim")
    ap.add_argument("--sailtrim", default=default_bin if os.path.exists(default_bin) else None,
                    help="sailtrim binary to time side by side with AVL (default: "
                         "target/release/sailtrim if built)")
    ap.add_argument("--avl-only", action="store_true", help="skip the OpenBLAS LU")
    args = ap.parse_args()
    if args.lu_worker:
        lu_worker(args.quick)
        return 0

    t0 = time.perf_counter()
    lu = None if args.avl_only else lu_bench(args.quick)
    avl = avl_bench(args.quick, args.sailtrim)
    import optvl  # noqa: F401  (already imported by avl_bench)

    data = {
        "date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "command": "python3 benches/peers/run_peers.py" + (" --quick" if args.quick else "")
                   + (" --avl-only" if args.avl_only else ""),
        "machine": machine_info(),
        "versions": versions(),
        "avl_version": "3.52 (as bundled in optvl)",
        "notes": [
            "AVL wall times are time.perf_counter around optvl execute_run() + get_total_forces() "
            "+ get_stab_derivs(), with AVL's cached matrices invalidated before each repetition "
            "(LAIC/LSRD/LVEL/LSOL/LSEN = false), i.e. AIC build, LU, velocity matrices, unit "
            "solutions, forces and stability derivatives every time; geometry loading is "
            "reported separately (load_geometry_wall_s_median).",
            "fortran_cpu_s_* come from optvl's timing=True output (Fortran cpu_time). optvl "
            "labels the AIC assembly 'LUDCMP' inside SETUP; it is reported here as aic_build. "
            "The AIC LU ('factorize') is optvl's bundled reference-LAPACK dgetrf, "
            "single-threaded, not OpenBLAS.",
            "setup = SETUP (AIC + velocity matrices) + factorize; solve = total - setup "
            "(6 unit back-substitutions, VELSUM twice, forces + stability derivatives, one Newton "
            "step on the operating variables).",
            "LU: scipy.linalg.lu_factor(overwrite_a=True, check_finite=False) on a fresh "
            "Fortran-ordered copy; first call discarded as warm-up; OpenBLAS limited to 1 thread "
            "by threadpoolctl; child process without OPENBLAS_CORETYPE / OPENBLAS_L2_SIZE.",
        ],
        "avl_optvl": avl,
        "openblas_lu_single_thread": lu,
        "script_wall_s": None,
    }
    data["script_wall_s"] = time.perf_counter() - t0
    with open(args.out, "w") as fh:
        json.dump(data, fh, indent=1)
        fh.write("\n")
    print(f"wrote {args.out} in {data['script_wall_s']:.1f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
