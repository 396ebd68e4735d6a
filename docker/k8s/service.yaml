apiVersion: v1
kind: Service
metadata:
  name: sailtrim
  labels:
    app.kubernetes.io/name: sailtrim
    app.kubernetes.io/component: api
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: sailtrim
    app.kubernetes.io/component: api
  ports:
    - name: http
      port: 80
      targetPort: http
      protocol: TCP
