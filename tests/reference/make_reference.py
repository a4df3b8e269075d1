#!/usr/bin/env python3
"""Runs `zipit make` on the reference models and compares every output file with the hashes in
make_reference.sha256 (written by --update). report.json is compared without its timings.

  make_reference.py ZIPIT [--update] [--data DIR]

The hashes hold for the reference build (Debian bookworm, GCC 12, Release, CHOLMOD): a change
that should not alter any output must leave them as they are; one that alters outputs on
purpose updates them in the same commit and says why."""
import argparse, hashlib, json, os, subprocess, sys, tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
HASHES = HERE / "make_reference.sha256"


def cases(data_dir):
    yield "t", [str(ROOT / "data/t_shape.off"), "--labels", str(ROOT / "data/t_shape.labels")]
    yield "torus", [str(ROOT / "data/torus.off"), "--labels", str(ROOT / "data/torus.labels")]
    cow = Path(data_dir) / "cow.off"
    if cow.exists():
        yield "cow-auto6", [str(cow), "--auto", "6"]
    else:
        print(f"make_reference: {cow} missing (scripts/fetch-test-data.sh), cow not compared", file=sys.stderr)


def without_timings(value):
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if not k.startswith("seconds")}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def digest(path):
    data = path.read_bytes()
    if path.name == "report.json":
        data = json.dumps(without_timings(json.loads(data)), sort_keys=True).encode()
    return hashlib.sha256(data).hexdigest()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("zipit")
    ap.add_argument("--update", action="store_true")
    ap.add_argument("--data", default=os.environ.get("ZIPIT_DATA_DIR",
                                                     str(Path.home() / ".cache/zipit/cgal-meshes")))
    args = ap.parse_args()
    got = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, argv in cases(args.data):
            out = Path(tmp) / name
            run = subprocess.run([args.zipit, "make", *argv, "--out", str(out), "--quiet"],
                                 capture_output=True, text=True)
            if run.returncode != 0:
                print(f"make_reference: {name}: exit {run.returncode}: {run.stderr.strip()}", file=sys.stderr)
                return 1
            for f in sorted(out.iterdir()):
                got[f"{name}/{f.name}"] = digest(f)
    if args.update:
        old = {}
        if HASHES.exists():
            for line in HASHES.read_text().splitlines():
                h, key = line.split()
                old[key] = h
        # A case that ran replaces all of its entries (a file it no longer writes must go);
        # a case that could not run (cow without the test meshes) keeps its old ones.
        ran = {key.split("/")[0] for key in got}
        old = {k: h for k, h in old.items() if k.split("/")[0] not in ran}
        old.update(got)
        HASHES.write_text("".join(f"{old[k]}  {k}\n" for k in sorted(old)))
        print(f"make_reference: wrote {len(got)} hashes to {HASHES}")
        return 0
    want = {}
    for line in HASHES.read_text().splitlines():
        h, key = line.split()
        want[key] = h
    compared = {k for k in want if k.split("/")[0] in {key.split("/")[0] for key in got}}
    bad = 0
    for key in sorted(compared | set(got)):
        if want.get(key) != got.get(key):
            bad += 1
            print(f"make_reference: {key}: " +
                  ("missing from this run" if key not in got else
                   "not in the reference" if key not in want else "differs"), file=sys.stderr)
    print(f"make_reference: {len(got) - bad} of {len(compared | set(got))} files identical to the reference")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
