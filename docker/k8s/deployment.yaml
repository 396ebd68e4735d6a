apiVersion: apps/v1
kind: Deployment
metadata:
  name: sailtrim
  labels:
    app.kubernetes.io/name: sailtrim
    app.kubernetes.io/component: api
spec:
  # The HPA owns the replica count once applied; this is the starting point
  # (and the floor, as the HPA's minReplicas).
  replicas: 2
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: sailtrim
      app.kubernetes.io/component: api
  strategy:
    type: RollingUpdate
    rollingUpdate:
      # Never go below the current capacity during a rollout: a new pod must be
      # Ready (/readyz) before an old one is terminated.
      maxUnavailable: 0
      maxSurge: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: sailtrim
        app.kubernetes.io/component: api
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9090"
        prometheus.io/path: /metrics
    spec:
      # preStop sleep (5 s) + SAILTRIM_DRAIN_TIMEOUT_S (15 s, itself >= the
      # 10 s deadline) + margin.
      terminationGracePeriodSeconds: 30
      automountServiceAccountToken: false
      enableServiceLinks: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 65532
        runAsGroup: 65532
        seccompProfile:
          type: RuntimeDefault
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: sailtrim
              app.kubernetes.io/component: api
      containers:
        - name: sailtrim
          image: sailtrim
          imagePullPolicy: IfNotPresent
          args: ["serve"]
          ports:
            - name: http
              containerPort: 8080
              protocol: TCP
            # /metrics only; the Service does not expose it.
            - name: metrics
              containerPort: 9090
              protocol: TCP
          env:
            - name: SAILTRIM_BIND
              value: "0.0.0.0:8080"
            - name: SAILTRIM_METRICS_BIND
              value: "0.0.0.0:9090"
            # One solver thread per CPU of the limit (rounded up). Solves are
            # CPU-bound, so more threads than the CFS quota only adds latency.
            - name: SAILTRIM_WORKERS
              valueFrom:
                resourceFieldRef:
                  containerName: sailtrim
                  resource: limits.cpu
                  divisor: "1"
            - name: SAILTRIM_DEADLINE_S
              value: "10"
            - name: SAILTRIM_MAX_BODY_BYTES
              value: "1048576"
            # - name: SAILTRIM_QUEUE            # waiting requests before 503; unset = one per worker
            #   value: "4"
            # Comma-separated browser origins; `none` = no cross-origin access.
            # An overlay sets the front end's, e.g. "https://planner.example.com".
            - name: SAILTRIM_CORS_ORIGINS
              value: "none"
            - name: SAILTRIM_MAX_CONNECTIONS
              value: "2048"
            - name: SAILTRIM_HEADER_READ_TIMEOUT_S
              value: "10"
            - name: SAILTRIM_BODY_READ_TIMEOUT_S
              value: "15"
            - name: SAILTRIM_WRITE_TIMEOUT_S
              value: "30"
            - name: SAILTRIM_DRAIN_TIMEOUT_S
              value: "15"
            - name: RUST_LOG
              value: info
          # Memory: a largest request (SAILTRIM_MAX_PANELS=4000) peaks at
          # ~400 MiB per busy worker, so limit ~= 100 MiB + workers x 400 MiB.
          resources:
            requests:
              cpu: "1"
              memory: 512Mi
            limits:
              cpu: "2"
              memory: 1Gi
          # Fast start: probe every second, give up after 30 s.
          startupProbe:
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 1
            timeoutSeconds: 1
            failureThreshold: 30
          # Alive: restarts the container only if the process is wedged.
          livenessProbe:
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 10
            timeoutSeconds: 2
            failureThreshold: 3
          # Ready: 503 while draining or overloaded takes the pod out of the
          # Service endpoints without restarting it.
          readinessProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            timeoutSeconds: 2
            successThreshold: 1
            failureThreshold: 2
          lifecycle:
            # Keep serving while kube-proxy / the ingress remove the endpoint,
            # then SIGTERM starts the drain. The `sleep` action needs no shell
            # (distroless has none); it is on by default from Kubernetes 1.30.
            preStop:
              sleep:
                seconds: 5
          securityContext:
            allowPrivilegeEscalation: false
            privileged: false
            readOnlyRootFilesystem: true
            runAsNonRoot: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: tmp
              mountPath: /tmp
      volumes:
        # The root filesystem is read-only; a small scratch /tmp just in case.
        - name: tmp
          emptyDir:
            sizeLimit: 16Mi
