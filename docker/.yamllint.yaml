# yamllint config for docker/ (compose, kustomize base, examples), used by
# scripts/lint-deploy.sh. yamllint's defaults, relaxed for long lines
# (descriptions, commands in comments) and optional `---` document starts.
extends: default

rules:
  line-length: disable
  document-start: disable
  comments:
    min-spaces-from-content: 1
  indentation:
    spaces: 2
    indent-sequences: consistent
