"""Schemathesis hooks for sailtrim's contract test.

`POST /v1/sweep` with `Accept: application/x-ndjson` streams one JSON object
per line, each a `SweepResultDto` (the schema of that media type). Every line
must parse and carry its `index` and `coordinates`; the first is returned for
schemathesis to validate against the schema.
"""
import json

import schemathesis


@schemathesis.deserializer("application/x-ndjson")
def ndjson(ctx, response):
    text = response.content.decode(response.encoding or "utf-8")
    lines = [json.loads(line) for line in text.splitlines() if line.strip()]
    for line in lines:
        if not isinstance(line, dict) or "index" not in line or "coordinates" not in line:
            raise ValueError(f"an NDJSON line is not a sweep result: {line!r:.200}")
    if not lines:
        raise ValueError("an empty NDJSON stream")
    return lines[0]
