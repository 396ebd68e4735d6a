apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: sailtrim
  labels:
    app.kubernetes.io/name: sailtrim
    app.kubernetes.io/component: api
spec:
  minAvailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: sailtrim
      app.kubernetes.io/component: api
  # Pods that are not Ready (e.g. crash-looping) may be evicted anyway, so a
  # broken rollout cannot block node drains.
  unhealthyPodEvictionPolicy: AlwaysAllow
