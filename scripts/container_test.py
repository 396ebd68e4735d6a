#!/usr/bin/env python3
"""Checks the offline image (docker/Containerfile.static) by running it in podman.

Run by scripts/container-test.sh (which installs podman, builds the image and
gives this script PyYAML); each check fails the run with a message saying what
broke:

  1. the image keeps in step with the distroless runtime stage of
     docker/Dockerfile (user, labels, environment, ports, health check, stop
     signal, entrypoint, command), and its config says so;
  2. `podman run --read-only` as the image's non-root user: the process runs
     as uid/gid 65532, the root filesystem refuses a write (only the /tmp
     tmpfs, as in the Deployment, takes one), the image's HEALTHCHECK turns
     healthy, the reference analysis and a short sweep (JSON and NDJSON) are
     answered and equal the same binary's CLI, /metrics is on its own port
     only;
  3. SIGTERM while a request is being solved: that request is answered in
     full, the process exits 0, within SAILTRIM_DRAIN_TIMEOUT_S;
  4. `podman kube play` of the kustomize output of docker/k8s (its Deployment,
     the image swapped for the local one, each container port published on
     127.0.0.1): the startup, readiness and liveness probes' paths answer 200
     through the published port within the startup probe's budget, and the pod
     runs with the read-only root filesystem, uid and resources asked for;
  5. the Indexed Job of docker/examples/sweep-indexed-job.yaml, its container's
     args for indices 0 and 1 of 2 shards in two containers at once: the merged
     rows equal one unsharded run.

Environment: IMAGE (localhost/sailtrim:static), SAILTRIM_BIN (the static binary
the image holds; its CLI gives the expected answers), PODMAN (podman),
CONTAINER_TEST_PORT (first of the host ports used, 18680; they are bound on
127.0.0.1 only).
"""

from __future__ import annotations

import copy
import json
import os
import re
import shutil
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "target" / "container-test"
IMAGE = os.environ.get("IMAGE", "localhost/sailtrim:static")
PODMAN = os.environ.get("PODMAN", "podman").split()
BIN = os.environ.get("SAILTRIM_BIN", "")
PORT0 = int(os.environ.get("CONTAINER_TEST_PORT", "18680"))
PREFIX = "sailtrim-ci-"
UID = 65532
ENTRY = "/usr/local/bin/sailtrim"

_timings: list[tuple[str, float]] = []


class Failed(Exception):
    pass


def check(cond: bool, what: str) -> None:
    if not cond:
        raise Failed(what)


def log(msg: str) -> None:
    print(msg, flush=True)


def podman(*args: str, check_rc: bool = True, timeout: float = 120, stdin: bytes | None = None) -> subprocess.CompletedProcess:
    cmd = [*PODMAN, *args]
    p = subprocess.run(cmd, input=stdin, capture_output=True, timeout=timeout)
    if check_rc and p.returncode != 0:
        raise Failed(f"`{' '.join(cmd)}` exited {p.returncode}: {p.stderr.decode(errors='replace').strip()}")
    return p


def inspect(name: str) -> dict:
    return json.loads(podman("inspect", "--type", "container", name).stdout)[0]


def http(method: str, url: str, body: bytes | None = None, headers: dict | None = None, timeout: float = 60) -> tuple[int, dict, bytes]:
    """(status, lower-cased headers, body); never raises for an HTTP status."""
    req = urllib.request.Request(url, data=body, method=method, headers=headers or {})
    try:
        with urllib.request.urlopen(req, timeout=timeout) as r:
            return r.status, {k.lower(): v for k, v in r.headers.items()}, r.read()
    except urllib.error.HTTPError as e:
        return e.code, {k.lower(): v for k, v in e.headers.items()}, e.read()


def post_json(url: str, doc, accept: str = "application/json", timeout: float = 60):
    return http("POST", url, json.dumps(doc).encode(), {"content-type": "application/json", "accept": accept}, timeout)


def wait_http(url: str, budget_s: float, want: int = 200, poll_s: float = 0.2) -> float:
    """Seconds until `url` answered `want`; fails after budget_s."""
    t0 = time.monotonic()
    last = "no answer"
    while time.monotonic() - t0 < budget_s:
        try:
            status, _, body = http("GET", url, timeout=2)
            if status == want:
                return time.monotonic() - t0
            last = f"{status} {body[:200]!r}"
        except (OSError, urllib.error.URLError) as e:
            last = str(e)
        time.sleep(poll_s)
    raise Failed(f"GET {url}: no {want} within {budget_s:g} s (last: {last})")


def proc_ids(pid: int) -> tuple[list[str], list[str]]:
    status = Path(f"/proc/{pid}/status").read_text()
    uid = re.search(r"^Uid:\s+(.*)$", status, re.M).group(1).split()
    gid = re.search(r"^Gid:\s+(.*)$", status, re.M).group(1).split()
    return uid, gid


def cli(*args: str, stdin: bytes | None = None) -> bytes:
    check(bool(BIN), "SAILTRIM_BIN is not set")
    p = subprocess.run([BIN, *args], input=stdin, capture_output=True, timeout=300)
    if p.returncode != 0:
        raise Failed(f"{BIN} {' '.join(args)} exited {p.returncode}: {p.stderr.decode(errors='replace')}")
    return p.stdout


def remove_containers() -> None:
    names = podman("ps", "-a", "--format", "{{.Names}}", check_rc=False).stdout.decode().split()
    mine = [n for n in names if n.startswith(PREFIX)]
    if mine:
        podman("rm", "-f", "-t", "0", *mine, check_rc=False)


# --- 1. the image's config --------------------------------------------------


def final_stage(path: Path, stage_re: str) -> list[str]:
    """The instructions of the stage whose FROM line matches stage_re, each on
    one line (continuations joined, comments dropped), FROM and COPY left out,
    the base image's label removed."""
    lines, cur = [], ""
    for raw in path.read_text().splitlines():
        s = raw.strip()
        if not cur and (not s or s.startswith("#")):
            continue
        if s.startswith("#"):
            continue
        cur += " " + s.rstrip("\\").strip() if cur else s.rstrip("\\").strip()
        if not s.endswith("\\"):
            lines.append(" ".join(cur.split()))
            cur = ""
    starts = [i for i, ln in enumerate(lines) if re.match(r"(?i)FROM\s", ln)]
    mine = [i for i in starts if re.search(stage_re, lines[i])]
    check(len(mine) == 1, f"{path}: no single stage matching {stage_re!r}")
    begin = mine[0]
    end = next((i for i in starts if i > begin), len(lines))
    out = []
    for ln in lines[begin + 1 : end]:
        if re.match(r"(?i)(COPY|FROM)\s", ln):
            continue
        out.append(re.sub(r'\s*org\.opencontainers\.image\.base\.name="[^"]*"', "", ln).rstrip(" \\"))
    return out


def check_image() -> None:
    distroless = final_stage(ROOT / "docker/Dockerfile", r"(?i)\sAS\s+runtime$")
    static = final_stage(ROOT / "docker/Containerfile.static", r"(?i)^FROM\s+scratch")
    if distroless != static:
        import difflib

        diff = "\n".join(difflib.unified_diff(distroless, static, "Dockerfile (runtime)", "Containerfile.static", lineterm=""))
        raise Failed(f"docker/Containerfile.static is out of step with docker/Dockerfile's runtime stage:\n{diff}")
    cfg = json.loads(podman("image", "inspect", IMAGE).stdout)[0]
    c = cfg["Config"]
    check(c.get("User") == f"{UID}:{UID}", f"image user {c.get('User')!r}, want {UID}:{UID}")
    check(c.get("Entrypoint") == [ENTRY], f"entrypoint {c.get('Entrypoint')}")
    check(c.get("Cmd") == ["serve"], f"cmd {c.get('Cmd')}")
    hc = cfg.get("Healthcheck") or cfg.get("HealthCheck") or c.get("Healthcheck") or {}
    check(hc.get("Test") == ["CMD", ENTRY, "healthcheck"], f"image health check {hc} (built with --format docker?)")
    check(set(c.get("ExposedPorts", {})) == {"8080/tcp", "9090/tcp"}, f"exposed ports {c.get('ExposedPorts')}")
    check(c.get("StopSignal") in ("SIGTERM", "15", "TERM"), f"stop signal {c.get('StopSignal')}")
    labels = c.get("Labels") or {}
    check(labels.get("org.opencontainers.image.title") == "sailtrim", f"labels {labels}")
    env = dict(e.split("=", 1) for e in c.get("Env", []))
    check(env.get("SAILTRIM_BIND") == "0.0.0.0:8080" and env.get("SAILTRIM_CORS_ORIGINS") == "none", f"env {env}")
    log(f"   image {IMAGE}: {cfg.get('Size', 0) / 1e6:.1f} MB, user {c['User']}, same runtime config as the distroless stage")


# --- 2. read-only, non-root service -----------------------------------------

SERVE = PREFIX + "serve"


def sweep_request(reference: dict) -> dict:
    # The README's sweep: 2 masses x 5 control values.
    return {
        "base": reference,
        "grid": [
            {"pointer": "/sail/mass_kg", "values": [10, 50]},
            {"pointer": "/control/value", "values": [0.2, 0.4, 0.6, 0.8, 1.0]},
        ],
        "output": "summary",
    }


def run_service(port: int, mport: int) -> dict:
    remove_containers()
    # Cold start: from `podman run` to the first 200 on /healthz through the
    # published port (the image is local; nothing is pulled).
    t_run = time.monotonic()
    podman(
        "run", "-d", "--name", SERVE,
        "--read-only", "--read-only-tmpfs=false", "--tmpfs", "/tmp:rw,size=16m,mode=1777",
        "--cap-drop", "all", "--security-opt", "no-new-privileges",
        "-p", f"127.0.0.1:{port}:8080", "-p", f"127.0.0.1:{mport}:9090",
        "-e", "SAILTRIM_WORKERS=2",
        IMAGE,
    )
    t_started = time.monotonic() - t_run
    cold = t_started + wait_http(f"http://127.0.0.1:{port}/healthz", 30, poll_s=0.02)
    log(f"   cold start: `podman run -d` returned after {t_started:.2f} s, /healthz 200 after {cold:.2f} s")
    info = inspect(SERVE)
    check(info["HostConfig"].get("ReadonlyRootfs") is True, "the container's root filesystem is not read-only")
    uid, gid = proc_ids(info["State"]["Pid"])
    check(set(uid) == {str(UID)} and set(gid) == {str(UID)}, f"the service runs as uid {uid} gid {gid}, want {UID}")

    # The image's own HEALTHCHECK (`sailtrim healthcheck` inside the container).
    t0 = time.monotonic()
    while True:
        hc = podman("healthcheck", "run", SERVE, check_rc=False)
        if hc.returncode == 0:
            break
        if time.monotonic() - t0 > 30:
            raise Failed(f"healthcheck never passed: {hc.stdout!r} {hc.stderr!r}\n{podman('logs', SERVE, check_rc=False).stderr.decode()}")
        time.sleep(0.3)
    state = inspect(SERVE)["State"]
    health = (state.get("Health") or state.get("Healthcheck") or {}).get("Status")
    check(health == "healthy", f"health status {health!r} after a passing healthcheck")
    log(f"   healthy after {time.monotonic() - t0:.1f} s; uid/gid {uid[0]}/{gid[0]}; read-only root")

    base = f"http://127.0.0.1:{port}"
    for path in ("/healthz", "/readyz"):
        status, _, body = http("GET", base + path)
        check(status == 200, f"GET {path}: {status} {body[:200]!r}")

    # The root filesystem refuses a write; the /tmp tmpfs takes one. The CLI's
    # `-o` writes a file, so it serves as the probe (no shell in the image).
    status, _, body = http("GET", base + "/v1/examples/reference")
    check(status == 200, f"GET /v1/examples/reference: {status}")
    reference = json.loads(body)
    small = json.dumps({**sweep_request(reference), "grid": [{"pointer": "/control/value", "values": [0.5]}]}).encode()
    w = podman("exec", "-i", SERVE, ENTRY, "sweep", "-", "-o", "/written-by-ci.csv", stdin=small, check_rc=False)
    check(w.returncode != 0 and b"ead-only" in w.stderr, f"a write to / did not fail as read-only: rc {w.returncode} {w.stderr!r}")
    w = podman("exec", "-i", SERVE, ENTRY, "sweep", "-", "-o", "/tmp/written-by-ci.csv", stdin=small, check_rc=False)
    check(w.returncode == 0, f"a write to /tmp failed: {w.stderr!r}")

    # The reference analysis: the service in the container answers what the
    # same binary's CLI computes on the host.
    status, headers, body = post_json(base + "/v1/analyze", reference)
    check(status == 200 and headers.get("content-type", "").startswith("application/json"), f"POST /v1/analyze: {status} {body[:300]!r}")
    served = json.loads(body)
    local = json.loads(cli("analyze"))
    check(served == local, "POST /v1/analyze in the container differs from `sailtrim analyze` on the host")
    sm = served.get("stability", {}).get("static_margin")
    log(f"   POST /v1/analyze (reference): 200, equal to the CLI's (static margin {sm})")

    # A short sweep, as one document and as NDJSON.
    sweep = sweep_request(reference)
    status, _, body = post_json(base + "/v1/sweep", sweep)
    check(status == 200, f"POST /v1/sweep: {status} {body[:300]!r}")
    doc = json.loads(body)
    results = doc.get("results", doc if isinstance(doc, list) else None)
    check(isinstance(results, list) and [r.get("index") for r in results] == list(range(10)), f"sweep results {str(doc)[:300]}")
    errors = [r["index"] for r in results if r.get("error")]
    check(not errors, f"sweep points failed: {errors}")
    status, headers, body = post_json(base + "/v1/sweep", sweep, accept="application/x-ndjson")
    check(status == 200 and "ndjson" in headers.get("content-type", ""), f"NDJSON sweep: {status} {headers.get('content-type')}")
    lines = [json.loads(x) for x in body.splitlines() if x.strip()]
    check(sorted(r.get("index") for r in lines) == list(range(10)), f"NDJSON sweep indices {[r.get('index') for r in lines]}")
    check(sorted(lines, key=lambda r: r["index"]) == results, "the NDJSON sweep's points differ from the JSON sweep's")
    log("   POST /v1/sweep (10 points): 200 as JSON and as NDJSON, the same points")

    # /metrics on its own port only (SAILTRIM_METRICS_BIND), not on the API's.
    status, _, body = http("GET", f"http://127.0.0.1:{mport}/metrics")
    check(status == 200 and b"http_requests" in body, f"GET :9090/metrics: {status} {body[:200]!r}")
    status, _, _ = http("GET", base + "/metrics")
    check(status == 404, f"GET :8080/metrics: {status}, want 404 (metrics only on their own port)")
    # Bad input: a typed problem, not a 500.
    status, headers, body = http("POST", base + "/v1/analyze", b"{", {"content-type": "application/json"})
    check(400 <= status < 500 and "problem+json" in headers.get("content-type", ""), f"bad JSON: {status} {headers.get('content-type')}")
    return reference


# --- 3. drain on SIGTERM ----------------------------------------------------


def slow_request(reference: dict, factor: int) -> dict:
    """The reference design with `factor` times the spanwise panels of each
    surface: one analysis of a few seconds on one worker."""
    req = copy.deepcopy(reference)

    def scale(node) -> None:
        if isinstance(node, dict):
            if isinstance(node.get("spanwise_panels"), int):
                node["spanwise_panels"] *= factor
            for v in node.values():
                scale(v)
        elif isinstance(node, list):
            for v in node:
                scale(v)

    scale(req)
    check(req != reference, "no spanwise_panels in the reference request to scale")
    return req


def metric(mport: int, name: str) -> float | None:
    try:
        _, _, body = http("GET", f"http://127.0.0.1:{mport}/metrics", timeout=2)
    except OSError:
        return None
    m = re.search(rf"^{name}(?:{{[^}}]*}})?\s+(\S+)$", body.decode(), re.M)
    return float(m.group(1)) if m else None


def check_drain(port: int, mport: int, reference: dict) -> None:
    base = f"http://127.0.0.1:{port}"
    env = dict(e.split("=", 1) for e in inspect(SERVE)["Config"]["Env"])
    drain_s = float(env.get("SAILTRIM_DRAIN_TIMEOUT_S", "15"))
    # A request long enough to be caught in flight: finer lattices until one
    # takes 1.5 s alone, or the next would pass the service's panel limit
    # (SAILTRIM_MAX_PANELS; the reference has ~600 panels, the limit 4000).
    found = None
    for factor in (2, 3, 4, 5, 6, 7, 8):
        cand = slow_request(reference, factor)
        t0 = time.monotonic()
        status, _, body = post_json(base + "/v1/analyze", cand)
        took = time.monotonic() - t0
        if status == 422 and b"more than the limit" in body and found is not None:
            break
        check(status == 200, f"the slow request alone ({factor}x spanwise panels): {status} {body[:300]!r}")
        found = (factor, cand, took, body)
        if took >= 1.5:
            break
    factor, req, solo, body = found
    expected = json.loads(body)
    check(solo > 0.8, f"the slow request takes only {solo:.2f} s: too quick to be in flight at SIGTERM")

    result: dict = {}

    def send() -> None:
        try:
            result["answer"] = post_json(base + "/v1/analyze", req, timeout=60)
        except Exception as e:  # noqa: BLE001  reported below
            result["error"] = e
        result["t"] = time.monotonic()

    thread = threading.Thread(target=send)
    thread.start()
    # Until the solver pool holds it (or at most a third of its solo time).
    t_sent = time.monotonic()
    while time.monotonic() - t_sent < solo / 3:
        if (metric(mport, "solver_pool_in_flight") or 0) >= 1:
            break
        time.sleep(0.05)
    t_kill = time.monotonic()
    podman("kill", "--signal", "TERM", SERVE)
    rc = podman("wait", SERVE, timeout=drain_s + 30).stdout.decode().strip()
    t_exit = time.monotonic()
    thread.join(60)
    logs = podman("logs", SERVE, check_rc=False).stderr.decode() + podman("logs", SERVE, check_rc=False).stdout.decode()
    check("error" not in result, f"the request in flight at SIGTERM was not answered: {result.get('error')}\n{logs[-2000:]}")
    status, _, body = result["answer"]
    check(status == 200, f"the request in flight at SIGTERM: {status} {body[:300]!r}")
    check(json.loads(body) == expected, "the request answered during the drain differs from the same request before")
    check(result["t"] > t_kill, "the request was answered before SIGTERM: nothing was drained")
    check(rc == "0", f"exit code {rc} after SIGTERM, want 0\n{logs[-2000:]}")
    check(t_exit - t_kill <= drain_s, f"exit {t_exit - t_kill:.1f} s after SIGTERM, beyond the drain timeout {drain_s:g} s")
    check("draining" in logs, "no drain in the log")
    log(
        f"   SIGTERM {t_kill - t_sent:.2f} s into a {solo:.1f} s request ({factor}x spanwise panels): answered 200 "
        f"{result['t'] - t_kill:.2f} s later, exit 0 after {t_exit - t_kill:.2f} s (drain timeout {drain_s:g} s)"
    )
    podman("rm", SERVE, check_rc=False)


# --- 4. kube play the Deployment --------------------------------------------


def render_k8s() -> tuple[list[dict], str]:
    base = ROOT / "docker/k8s"
    for cmd, how in ((["kubectl", "kustomize", str(base)], "kubectl kustomize"), (["kustomize", "build", str(base)], "kustomize build")):
        if shutil.which(cmd[0]):
            p = subprocess.run(cmd, capture_output=True, timeout=60)
            if p.returncode == 0:
                docs = [d for d in yaml.safe_load_all(p.stdout) if d]
                # Keep the fallback honest for machines without the tool.
                key = lambda d: (d.get("kind", ""), d.get("metadata", {}).get("name", ""))  # noqa: E731
                check(sorted(render_fallback(base), key=key) == sorted(docs, key=key),
                      f"render_fallback differs from `{how}`: teach it what docker/k8s/kustomization.yaml now uses")
                return docs, how
            log(f"   {how} failed ({p.stderr.decode(errors='replace').strip()[:200]}); rendering here")
    return render_fallback(base), "the kustomization's labels and images applied here (no kubectl/kustomize)"


def render_fallback(base: Path) -> list[dict]:
    """The subset of kustomize that docker/k8s/kustomization.yaml uses:
    `resources` (files), `labels` (metadata only, without selectors or
    templates) and `images`. Anything else fails, rather than render wrong."""
    k = yaml.safe_load((base / "kustomization.yaml").read_text())
    known = {"apiVersion", "kind", "resources", "labels", "images"}
    check(set(k) <= known, f"kustomization.yaml uses {set(k) - known}: install kubectl or kustomize")
    docs = []
    for r in k.get("resources", []):
        docs += [d for d in yaml.safe_load_all((base / r).read_text()) if d]
    for spec in k.get("labels", []):
        check(not spec.get("includeSelectors") and not spec.get("includeTemplates"), "labels into selectors/templates: install kubectl")
        for d in docs:
            d.setdefault("metadata", {}).setdefault("labels", {}).update(spec.get("pairs", {}))
    for img in k.get("images", []):
        for d in docs:
            for c in d.get("spec", {}).get("template", {}).get("spec", {}).get("containers", []):
                name, _, tag = c["image"].partition(":")
                if name == img["name"]:
                    c["image"] = img.get("newName", name) + ":" + str(img.get("newTag", tag or "latest"))
    return docs


def check_kube_play(port0: int) -> None:
    docs, how = render_k8s()
    deployments = [d for d in docs if d.get("kind") == "Deployment"]
    check(len(deployments) == 1, f"{len(deployments)} Deployments in the render of docker/k8s")
    dep = copy.deepcopy(deployments[0])
    pod_spec = dep["spec"]["template"]["spec"]
    check(len(pod_spec["containers"]) == 1, "one container expected in the Deployment")
    ctr = pod_spec["containers"][0]
    log(f"   rendered by {how}; image {ctr['image']} -> {IMAGE}")
    ctr["image"] = IMAGE
    dep["spec"]["replicas"] = 1
    # Publish every container port on 127.0.0.1 (kube play has no --publish).
    host_port = {}
    for i, p in enumerate(ctr.get("ports", [])):
        p["hostPort"] = port0 + i
        p["hostIP"] = "127.0.0.1"
        host_port[p["containerPort"]] = port0 + i
        if "name" in p:
            host_port[p["name"]] = port0 + i
    OUT.mkdir(parents=True, exist_ok=True)
    play = OUT / "deployment.play.yaml"
    play.write_text(yaml.safe_dump(dep, sort_keys=False))
    podman("kube", "down", str(play), check_rc=False)
    t0 = time.monotonic()
    podman("kube", "play", str(play), timeout=180)
    try:
        # A Deployment's pod is <name>-pod-<replica> in podman 4.3 (<name>-pod
        # in 4.0-4.2), its container <pod>-<container>.
        names = podman("ps", "-a", "--format", "{{.Names}}").stdout.decode().split()
        pattern = re.escape(dep["metadata"]["name"]) + r"-pod(-\d+)?-" + re.escape(ctr["name"])
        found = [n for n in names if re.fullmatch(pattern, n)]
        check(len(found) == 1, f"kube play: no single container named like {pattern!r} in {names}")
        name = found[0]
        pod = name[: -len(ctr["name"]) - 1]

        def probe_url(kind: str) -> str:
            probe = ctr.get(kind)
            check(probe is not None and "httpGet" in probe, f"the Deployment has no httpGet {kind}")
            hg = probe["httpGet"]
            check(hg["port"] in host_port, f"{kind} port {hg['port']!r} is not a container port")
            return f"http://127.0.0.1:{host_port[hg['port']]}{hg.get('path', '/')}"

        startup = ctr.get("startupProbe", {})
        budget = startup.get("periodSeconds", 10) * startup.get("failureThreshold", 3) if startup else 30
        waited = {}
        for kind in ("startupProbe", "readinessProbe", "livenessProbe"):
            if kind == "startupProbe" and kind not in ctr:
                continue
            url = probe_url(kind)
            waited[kind] = wait_http(url, budget)
            log(f"   {kind} {url.split(str(host_port[ctr[kind]['httpGet']['port']]), 1)[1]} via 127.0.0.1:{host_port[ctr[kind]['httpGet']['port']]}: 200 ({time.monotonic() - t0:.1f} s after kube play)")
        info = inspect(name)
        hc = info["HostConfig"]
        sc = ctr.get("securityContext", {})
        check(sc.get("readOnlyRootFilesystem") is True, "the Deployment's container does not ask for readOnlyRootFilesystem")
        check(hc.get("ReadonlyRootfs") is True, "kube play: the pod's root filesystem is not read-only")
        uid, _ = proc_ids(info["State"]["Pid"])
        want_uid = str(sc.get("runAsUser", pod_spec.get("securityContext", {}).get("runAsUser", UID)))
        check(set(uid) == {want_uid}, f"kube play: uid {uid}, want {want_uid}")
        env = dict(e.split("=", 1) for e in info["Config"]["Env"])
        limits = ctr.get("resources", {}).get("limits", {})
        if "cpu" in limits:
            check(env.get("SAILTRIM_WORKERS") == str(limits["cpu"]).strip('"'), f"SAILTRIM_WORKERS={env.get('SAILTRIM_WORKERS')} for limits.cpu {limits['cpu']}")
        if "memory" in limits and limits["memory"].endswith("Gi"):
            check(hc.get("Memory") == int(limits["memory"][:-2]) * 2**30, f"memory limit {hc.get('Memory')} for {limits['memory']}")
        # An analysis through the pod's published port, with the pod's settings.
        api = host_port.get("http", port0)
        status, _, body = http("GET", f"http://127.0.0.1:{api}/v1/examples/reference")
        check(status == 200, f"pod: GET /v1/examples/reference {status}")
        status, _, body = post_json(f"http://127.0.0.1:{api}/v1/analyze", json.loads(body))
        check(status == 200, f"pod: POST /v1/analyze {status} {body[:300]!r}")
        log(f"   pod {pod}: uid {uid[0]}, read-only root, SAILTRIM_WORKERS={env.get('SAILTRIM_WORKERS')}, memory limit {limits.get('memory')}; POST /v1/analyze 200")
    finally:
        podman("kube", "down", str(play), check_rc=False)


# --- 5. the Indexed Job's shards --------------------------------------------


def check_job_shards(reference: dict) -> None:
    job = yaml.safe_load((ROOT / "docker/examples/sweep-indexed-job.yaml").read_text())
    check(job.get("kind") == "Job" and job["spec"].get("completionMode") == "Indexed", "not an Indexed Job")
    completions = int(job["spec"]["completions"])
    spec = job["spec"]["template"]["spec"]
    ctr = spec["containers"][0]
    args = ctr["args"]
    mounts = {v["name"]: v for v in ctr.get("volumeMounts", [])}
    cm_volume = next(v for v in spec["volumes"] if "configMap" in v)
    mount = mounts[cm_volume["name"]]["mountPath"]
    sec = {**spec.get("securityContext", {}), **ctr.get("securityContext", {})}
    user = f"{sec.get('runAsUser', UID)}:{sec.get('runAsGroup', UID)}"
    shards = 2

    def shard_args(i: int | None) -> list[str]:
        out = []
        for a in args:
            if "$(JOB_COMPLETION_INDEX)" in a:
                check(a == f"$(JOB_COMPLETION_INDEX)/{completions}", f"unexpected shard argument {a!r}")
                a = f"{i}/{shards}"
            out.append(a)
        if i is None:  # the unsharded run: the same args without --shard I/N
            k = out.index("--shard")
            del out[k : k + 2]
        return out

    # 3 masses x 4 control values: the shards split inside the grid.
    sweep = {**sweep_request(reference), "grid": [
        {"pointer": "/sail/mass_kg", "values": [10, 30, 50]},
        {"pointer": "/control/value", "values": [0.3, 0.5, 0.7, 0.9]},
    ]}
    indir = OUT / "job-input"
    indir.mkdir(parents=True, exist_ok=True)
    key = next(a for a in args if a.startswith(mount + "/"))
    (indir / Path(key).name).write_text(json.dumps(sweep))
    os.chmod(indir, 0o755)
    os.chmod(indir / Path(key).name, 0o644)

    def start(i: int | None) -> subprocess.Popen:
        name = PREFIX + ("job-all" if i is None else f"job-{i}")
        cmd = [*PODMAN, "run", "--rm", "--name", name, "--read-only", "--user", user, "--cap-drop", "all",
               "--security-opt", "no-new-privileges", "-v", f"{indir}:{mount}:ro,Z"]
        if i is not None:
            cmd += ["-e", f"JOB_COMPLETION_INDEX={i}"]
        return subprocess.Popen([*cmd, IMAGE, *shard_args(i)], stdout=subprocess.PIPE, stderr=subprocess.PIPE)

    def rows(p: subprocess.Popen, what: str) -> list[dict]:
        out, err = p.communicate(timeout=300)
        check(p.returncode == 0, f"{what}: exit {p.returncode}: {err.decode(errors='replace')[-1000:]}")
        return [json.loads(x) for x in out.splitlines() if x.strip()]

    t0 = time.monotonic()
    procs = [start(i) for i in range(shards)]
    parts = [rows(p, f"shard {i}/{shards}") for i, p in enumerate(procs)]
    t_shards = time.monotonic() - t0
    whole = rows(start(None), "the unsharded run")
    n = len(whole)
    check(n == 12 and sorted(r["index"] for r in whole) == list(range(n)), f"unsharded run: {n} rows")
    for i, part in enumerate(parts):
        check(part, f"shard {i} is empty")
    seen = [r["index"] for part in parts for r in part]
    check(sorted(seen) == list(range(n)) and len(set(seen)) == n, f"the shards' indices {seen} do not cover 0..{n - 1} once each")
    merged = sorted((r for part in parts for r in part), key=lambda r: r["index"])
    # Equal up to the trim solver's round-off: a shard's first point starts its
    # continuation from the base design, not from the point before it in the
    # unsharded run, so Newton lands within ~1e-12 of the same trim, not on
    # the same bits. Everything but floats (indices, errors, counts) exactly.
    mismatch, worst = first_mismatch(merged, sorted(whole, key=lambda r: r["index"]))
    check(mismatch is None, f"the merged shards differ from the unsharded run at {mismatch}")
    errors = [r["index"] for r in merged if r.get("error")]
    check(not errors, f"sweep points failed: {errors}")
    log(
        f"   args {' '.join(shard_args(0))}: shards of {[len(p) for p in parts]} rows in {t_shards:.1f} s; "
        f"merged = the unsharded {n} rows (largest relative difference {worst:.1e}, tolerance {REL_TOL:g})"
    )


REL_TOL = 1e-9


def first_mismatch(a, b, path: str = "") -> tuple[str | None, float]:
    """(where a and b first differ, or None; the largest relative difference
    of their floats). Floats agree within REL_TOL (relative, 1e-12 absolute
    near zero); all else exactly."""
    if isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or a is None:
        return (None if a == b else f"{path or '/'}: {a!r} != {b!r}"), 0.0
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        if isinstance(a, int) and isinstance(b, int):
            return (None if a == b else f"{path}: {a} != {b}"), 0.0
        rel = abs(a - b) / max(abs(a), abs(b), 1e-300)
        ok = abs(a - b) <= 1e-12 or rel <= REL_TOL
        return (None if ok else f"{path}: {a!r} != {b!r} (relative {rel:.1e})"), rel
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) != set(b):
            return f"{path or '/'}: keys {sorted(set(a) ^ set(b))}", 0.0
        items = [(f"{path}/{k}", a[k], b[k]) for k in a]
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return f"{path or '/'}: {len(a)} != {len(b)} items", 0.0
        items = [(f"{path}/{i}", x, y) for i, (x, y) in enumerate(zip(a, b))]
    else:
        return f"{path or '/'}: {type(a).__name__} != {type(b).__name__}", 0.0
    worst = 0.0
    for where, x, y in items:
        m, w = first_mismatch(x, y, where)
        if m is not None:
            return m, w
        worst = max(worst, w)
    return None, worst


def main() -> int:
    steps = [
        ("image config = the distroless runtime stage", lambda: check_image()),
    ]
    port, mport = PORT0, PORT0 + 1
    state: dict = {}
    steps += [
        ("run --read-only, non-root: health, analysis, sweep", lambda: state.update(reference=run_service(port, mport))),
        ("SIGTERM during a request: drain", lambda: check_drain(port, mport, state["reference"])),
        ("kube play docker/k8s (kustomize output)", lambda: check_kube_play(PORT0 + 2)),
        ("Indexed Job: 2 shards in 2 containers = 1 unsharded run", lambda: check_job_shards(state["reference"])),
    ]
    t_all = time.monotonic()
    try:
        for title, fn in steps:
            log(f"-- {title}")
            t0 = time.monotonic()
            fn()
            _timings.append((title, time.monotonic() - t0))
    except Failed as e:
        log(f"container-test: FAILED: {e}")
        return 1
    finally:
        remove_containers()
    log("container-test: all checks passed in " + f"{time.monotonic() - t_all:.1f} s (" + ", ".join(f"{t:.1f} s" for _, t in _timings) + ")")
    return 0


if __name__ == "__main__":
    sys.exit(main())
