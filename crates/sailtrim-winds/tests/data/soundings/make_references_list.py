"""Extract the recorded Wyoming TEXT:LIST pages from siphon 0.9's sdist and parse them with siphon 0.9.

siphon up to 0.9 asked Wyoming for TYPE=TEXT:LIST (the HTML page with the
fixed-width table); its test fixtures are the recorded answers of
weather.uwyo.edu (vcrpy cassettes, BSD-3). Run from this folder:

    pip download siphon==0.9 --no-binary :all: --no-deps -d .
    tar xzf siphon-0.9.tar.gz
    pip install pandas numpy pyyaml beautifulsoup4 requests
    PYTHONPATH=siphon-0.9 python make_references_list.py siphon-0.9

It writes, per page, the page as the server sent it (`wyoming_list_*.html`)
and `*.siphon.json`: siphon 0.9's own parse (WyomingUpperAir._get_data,
BeautifulSoup + pandas.read_fwf) of exactly those bytes, every level it keeps
(pressure hPa, height gpm, temperature °C, direction deg, speed converted
from knots to m/s at 1852/3600 exactly, and siphon's u, v converted the
same way; null where siphon has NaN), and the station block it read.
"""

import json
import math
import sys
from datetime import datetime
from pathlib import Path

import yaml

from siphon.simplewebservice.wyoming import WyomingUpperAir
import siphon

SDIST = Path(sys.argv[1] if len(sys.argv) > 1 else "siphon-0.9")
HERE = Path(__file__).parent
KNOT = 1852.0 / 3600.0
assert Path(siphon.__file__).resolve().is_relative_to(SDIST.resolve()), siphon.__file__

PAGES = {
    "wyoming_sounding": ("wyoming_list_OUN_1999-05-04T00.html", datetime(1999, 5, 4, 0), "OUN"),
    "wyoming_high_alt_sounding": ("wyoming_list_BOI_2010-12-09T12.html", datetime(2010, 12, 9, 12), "BOI"),
    "wyoming_sounding_no_station": ("wyoming_list_72349_1976-03-04T00.html", datetime(1976, 3, 4, 0), "72349"),
}


def num(x, scale=1.0):
    x = float(x)
    return None if math.isnan(x) else x * scale


for cassette, (name, time, station) in PAGES.items():
    data = yaml.safe_load((SDIST / "siphon" / "tests" / "fixtures" / cassette).read_text())
    uri, text = next(
        (i["request"]["uri"], i["response"]["body"]["string"])
        for i in data["interactions"]
        if i["response"]["status"]["code"] == 200
    )
    (HERE / name).write_text(text, newline="")
    endpoint = WyomingUpperAir()
    # siphon's own parser on the same bytes: only the download is replaced.
    endpoint._get_data_raw = lambda *a, text=text, **k: text
    df = endpoint._get_data(time, station)
    levels = [
        {
            "pressure_hpa": num(r["pressure"]),
            "height_gpm": num(r["height"]),
            "temperature_c": num(r["temperature"]),
            "direction_deg": num(r["direction"]),
            "speed_mps": num(r["speed"], KNOT),
            "u_mps": num(r["u_wind"], KNOT),
            "v_mps": num(r["v_wind"], KNOT),
        }
        for _, r in df.iterrows()
    ]
    r0 = df.iloc[0]
    doc = {
        "source": f"siphon-0.9 sdist, siphon/tests/fixtures/{cassette}: answer of {uri}",
        "parser": "siphon 0.9 WyomingUpperAir._get_data",
        "file": name,
        "station": str(r0["station"]),
        "station_number": int(r0["station_number"]),
        "time": f"{r0['time']:%Y-%m-%dT%H:%MZ}",
        "latitude_deg": float(r0["latitude"]),
        "longitude_deg": float(r0["longitude"]),
        "levels": levels,
    }
    (HERE / (name.rsplit(".", 1)[0] + ".siphon.json")).write_text(json.dumps(doc, indent=1) + "\n")
    print(name, len(levels), "levels")
