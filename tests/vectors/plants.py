"""Runs a test file that `raysteps vectors --format pytest` wrote against tracer.py once
right and once with each mistake planted, in one process (the tracer reloaded for each),
and prints as JSON the tests that failed each time: {"": [...], "mistake_…": [...]}.

Usage: python3 plants.py TEST_FILE MISTAKE...
"""

import importlib
import json
import os
import sys

path, plants = sys.argv[1], sys.argv[2:]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
os.environ["RAYSTEPS_ADAPTER"] = "tracer"
spec = importlib.util.spec_from_file_location("vectors_under_test", path)
out = {}
for plant in [""] + plants:
    os.environ["RAYSTEPS_PLANT"] = plant
    import tracer

    importlib.reload(tracer)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    failed, ran = [], 0
    for name in sorted(n for n in dir(module) if n.startswith("test_")):
        ran += 1
        try:
            getattr(module, name)()
        except AssertionError:
            failed.append(name)
    out[plant] = failed
    out["ran"] = ran
print(json.dumps(out))
