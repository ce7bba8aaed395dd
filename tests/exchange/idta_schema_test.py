"""gantry export --idta: every submodel file it writes is valid against the AAS V3.0 JSON schema
(tests/data/aas/aas.json), for the FP 4 (linear and rotary axes, a cycle), the FP 4 with a [duty]
(a UsageProfile) and a scenario without a cycle. Run by CTest with Debian's python3 and python3-jsonschema:
    python3 idta_schema_test.py GANTRY_BINARY SOURCE_DIR WORK_DIR"""
import json
import pathlib
import shutil
import subprocess
import sys

import jsonschema

gantry, source, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
schema = json.loads((source / "tests" / "data" / "aas" / "aas.json").read_text())
validator = jsonschema.Draft201909Validator(schema)
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
with_duty = work / "fp4_duty.toml"
subprocess.run([gantry, "example", "--general", "-o", str(with_duty)], check=True)
with_duty.write_text(with_duty.read_text() + "\n[duty]\ncycles_per_hour = 120\nhours_per_day = 16\ndays_per_year = 250\n")
scenarios = {"fp4": [], "fp4_duty": [str(with_duty)], "vertical": [str(source / "examples" / "vertical_axis.toml")]}
checked = 0
for name, args in scenarios.items():
    out = work / name
    subprocess.run([gantry, "export", *args, "--idta", str(out), "--rate", "100Hz"], check=True)
    files = sorted(out.glob("*.json"))
    assert files, f"{name}: no submodel written"
    assert ("UsageProfile" in files[0].read_text()) == (name == "fp4_duty"), name
    for f in files:
        errors = list(validator.iter_errors(json.loads(f.read_text())))
        for e in errors:
            print(f"{f}: {list(e.absolute_path)}: {e.message[:300]}")
        assert not errors, f"{f}: {len(errors)} schema errors"
        checked += 1
print(f"{checked} submodel files valid against {schema['title']}")
