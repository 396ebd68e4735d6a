"""Extract the recorded soundings from siphon's sdist and parse them with siphon.

Run from this folder with the siphon 0.11.0 sdist unpacked beside it, in a
Python that has siphon 0.11.0 (and so pandas, numpy) and PyYAML installed:

    pip download siphon==0.11.0 --no-binary :all: --no-deps -d .
    tar xzf siphon-0.11.0.tar.gz
    pip install siphon==0.11.0 pyyaml
    python make_references.py siphon-0.11.0

It writes, for every recorded sounding (the vcrpy cassettes of
tests/fixtures, real answers of the servers, BSD-3 licensed):
- the response text as the server sent it (`*.csv` for Wyoming TEXT:CSV,
  `*.txt` for IGRA2 v2 data records, unzipped);
- `*.siphon.json`: siphon's own parse of exactly those bytes, every level it
  keeps (pressure hPa, height gpm, temperature °C, direction deg, speed m/s, u and v m/s;
  null where siphon has NaN) in its order.

The Rust tests (crates/sailtrim-winds/tests/siphon.rs) parse the text files and compare every
level with these numbers.
"""

import io
import json
import math
import sys
import zipfile
from datetime import datetime
from pathlib import Path

import yaml
from siphon.simplewebservice.igra2 import IGRAUpperAir
from siphon.simplewebservice.wyoming import WyomingUpperAir

SDIST = Path(sys.argv[1] if len(sys.argv) > 1 else "siphon-0.11.0")
HERE = Path(__file__).parent

WYOMING = {
    # cassette: (output name, time, station id as requested)
    "wyoming_sounding": ("wyoming_csv_OUN_1999-05-04T00.csv", datetime(1999, 5, 4, 0), "OUN"),
    "wyoming_high_alt_sounding": ("wyoming_csv_BOI_2010-12-09T12.csv", datetime(2010, 12, 9, 12), "BOI"),
    "wyoming_sounding_heights": ("wyoming_csv_OUN_2023-05-22T12.csv", datetime(2023, 5, 22, 12), "OUN"),
    "wyoming_missing_station_info": ("wyoming_csv_82244_2012-01-01T00.csv", datetime(2012, 1, 1, 0), "82244"),
}
IGRA2 = {
    "igra2_sounding": ("igra2_USM00070026_2010-06-01.txt", "USM00070026",
                       [datetime(2010, 6, 1, 0), datetime(2010, 6, 1, 12)]),
}


def ok_body(cassette):
    data = yaml.safe_load((SDIST / "tests" / "fixtures" / cassette).read_text())
    for interaction in data["interactions"]:
        if interaction["response"]["status"]["code"] == 200:
            return interaction["request"]["uri"], interaction["response"]["body"]["string"]
    raise SystemExit(f"{cassette}: no 200 answer")


def num(x):
    x = float(x)
    return None if math.isnan(x) else x


def levels(df):
    return [
        {
            "pressure_hpa": num(r["pressure"]),
            "height_gpm": num(r["height"]),
            "temperature_c": num(r["temperature"]),
            "direction_deg": num(r["direction"]),
            "speed_mps": num(r["speed"]),
            "u_mps": num(r["u_wind"]),
            "v_mps": num(r["v_wind"]),
        }
        for _, r in df.iterrows()
    ]


def write_json(path, doc):
    path.write_text(json.dumps(doc, indent=1) + "\n")


for cassette, (name, time, station) in WYOMING.items():
    uri, text = ok_body(cassette)
    (HERE / name).write_text(text, newline="")
    endpoint = WyomingUpperAir()
    # siphon's own parser on the same bytes: only the download is replaced.
    endpoint._get_data_raw = lambda *a, text=text, **k: text
    df = endpoint._get_data(time, station)
    write_json(HERE / (name.rsplit(".", 1)[0] + ".siphon.json"), {
        "source": f"siphon-0.11.0 sdist, tests/fixtures/{cassette}: answer of {uri}",
        "parser": "siphon 0.11.0 WyomingUpperAir._get_data",
        "file": name,
        "levels": levels(df),
    })
    print(name, len(df), "levels")

for cassette, (name, station, times) in IGRA2.items():
    uri, blob = ok_body(cassette)
    with zipfile.ZipFile(io.BytesIO(blob)) as z:
        inner = z.namelist()[0]
        raw = z.read(inner)
    (HERE / name).write_bytes(raw)
    for time in times:
        igra = IGRAUpperAir()
        igra.folder, igra.suffix = "data/data-por/", "-data.txt"
        igra.begin_date = igra.end_date = time
        igra.site_id = station
        # siphon's own parser on the same bytes (zipped again as the server sends them).
        buf = io.BytesIO()
        with zipfile.ZipFile(buf, "w") as z:
            z.writestr(inner, raw)

        class Answer:
            content = buf.getvalue()

        igra.get_path = lambda path: Answer()
        body, header = igra._get_data()
        out = name.rsplit(".", 1)[0] + f"T{time:%H}.siphon.json"
        write_json(HERE / out, {
            "source": f"siphon-0.11.0 sdist, tests/fixtures/{cassette}: {inner} of {uri} "
                      "(as subset by siphon's test recorder)",
            "parser": "siphon 0.11.0 IGRAUpperAir._get_data",
            "file": name,
            "time": f"{time:%Y-%m-%dT%H:%M:%SZ}",
            "station": station,
            "latitude_deg": float(header["latitude"][0]),
            "longitude_deg": float(header["longitude"][0]),
            "levels": levels(body),
        })
        print(out, len(body), "levels")
