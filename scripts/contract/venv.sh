# Sourced by .ci/contract and scripts/gen-python-client.sh: makes (once) the
# venv of scripts/contract/requirements.txt and sets `contract_venv` to it.
# The venv is remade when the requirements change.
contract_venv="${CONTRACT_VENV:-target/contract-venv}"
# Absolute: the generator runs its post hooks (ruff) from the output directory.
case "$contract_venv" in /*) ;; *) contract_venv="$PWD/$contract_venv" ;; esac
contract_requirements="scripts/contract/requirements.txt"
if ! cmp -s "$contract_requirements" "$contract_venv/requirements.txt" 2>/dev/null; then
  rm -rf "$contract_venv"
  python3 -m venv "$contract_venv"
  "$contract_venv/bin/python" -m pip install --quiet --disable-pip-version-check --no-input \
    -r "$contract_requirements"
  cp "$contract_requirements" "$contract_venv/requirements.txt"
fi
