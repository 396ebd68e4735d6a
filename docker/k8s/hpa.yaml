apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: sailtrim
  labels:
    app.kubernetes.io/name: sailtrim
    app.kubernetes.io/component: api
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: sailtrim
  minReplicas: 2
  maxReplicas: 10
  metrics:
    # Utilisation is relative to the CPU *request* (1 core), so 70 % is
    # ~0.7 cores busy on average per pod.
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    scaleUp:
      stabilizationWindowSeconds: 0
      policies:
        - type: Percent
          value: 100
          periodSeconds: 30
    scaleDown:
      stabilizationWindowSeconds: 300
      policies:
        - type: Pods
          value: 1
          periodSeconds: 60
