# openapi-python-client's configuration for clients/python
# (scripts/gen-python-client.sh).
project_name_override: sailtrim-client
package_name_override: sailtrim_client
post_hooks:
  - "ruff check . --fix-only --quiet"
  - "ruff format . --quiet"
