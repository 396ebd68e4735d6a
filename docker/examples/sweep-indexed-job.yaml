# EXAMPLE, not part of the kustomize base: a very large offline parameter
# sweep as a Kubernetes Indexed Job.
#
# Why not through the HTTP service: each request is bounded by
# SAILTRIM_DEADLINE_S (10 s) and SAILTRIM_MAX_BODY_BYTES (1 MiB), and the
# service's CPU is sized for interactive traffic. A sweep of 10^5-10^6 design
# points (~20 ms of one core each) is batch work: split it into N shards, and
# let each pod of an Indexed Job solve shard $(JOB_COMPLETION_INDEX) with the
# same image, run as a CLI, then exit.
#
# The Job controller sets JOB_COMPLETION_INDEX (0..completions-1) in every pod;
# Kubernetes itself expands $(JOB_COMPLETION_INDEX) in `args`, so no shell is
# needed (the image is distroless).
#
# Each pod runs `sailtrim sweep` on the same sweep file with
# `--shard $(JOB_COMPLETION_INDEX)/100`: a contiguous block of the points
# (continuation along the control still works), original indices kept, one
# NDJSON line per point on standard output. The sweep file comes from a
# ConfigMap (at most 1 MiB; use a PersistentVolumeClaim for more, and for the
# outputs).
#
#   kubectl apply -f docker/examples/sweep-indexed-job.yaml
#   kubectl wait --for=condition=complete job/sailtrim-sweep --timeout=2h
#   kubectl logs -l job-name=sailtrim-sweep --prefix --tail=-1 > results.jsonl
apiVersion: batch/v1
kind: Job
metadata:
  name: sailtrim-sweep
  labels:
    app.kubernetes.io/name: sailtrim
    app.kubernetes.io/component: sweep
spec:
  completionMode: Indexed
  completions: 100        # number of shards
  parallelism: 10         # pods at once (x 1 CPU each; the CLI solves on one thread)
  # Retry a failed shard up to twice on its own; give up on the whole Job if
  # more than 5 shards fail for good (Kubernetes >= 1.29 beta, GA in 1.33).
  backoffLimitPerIndex: 2
  maxFailedIndexes: 5
  ttlSecondsAfterFinished: 86400
  template:
    metadata:
      labels:
        app.kubernetes.io/name: sailtrim
        app.kubernetes.io/component: sweep
    spec:
      restartPolicy: Never   # required by backoffLimitPerIndex
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 65532
        runAsGroup: 65532
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: sweep
          image: sailtrim:0.1.0
          args: ["sweep", "/sweep/in/sweep.json", "--format", "ndjson", "--threads", "1",
                 "--max-points", "1000000", "--shard", "$(JOB_COMPLETION_INDEX)/100"]
          resources:
            requests:
              cpu: "1"
              memory: 256Mi
            limits:
              cpu: "1"
              memory: 768Mi   # one worker: ~400 MiB at 4000 panels
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: sweep-input
              mountPath: /sweep/in
              readOnly: true
      volumes:
        - name: sweep-input
          configMap:
            name: sailtrim-sweep-input   # key sweep.json: the body of POST /v1/sweep
