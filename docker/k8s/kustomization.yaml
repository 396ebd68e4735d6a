# Kustomize base for the sailtrim HTTP service.
#
#   kubectl kustomize docker/k8s          # render
#   kubectl apply -k docker/k8s           # apply (into the current namespace)
#
# Overlays should set at least the namespace and the image, e.g.
#
#   resources: [../../docker/k8s]         # path to this base
#   namespace: sailtrim
#   images:
#     - name: sailtrim
#       newName: registry.example.com/sailtrim
#       newTag: 0.1.0
#
# Offline sweeps do not belong in this base: see ../examples/sweep-indexed-job.yaml.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization

labels:
  - pairs:
      app.kubernetes.io/part-of: sailtrim
      app.kubernetes.io/managed-by: kustomize
    includeSelectors: false

resources:
  - deployment.yaml
  - service.yaml
  - hpa.yaml
  - pdb.yaml

images:
  - name: sailtrim
    newTag: 0.1.0
