#!/usr/bin/env python3
"""inertc against GNU Gama's gama-local on the same parameter-free adjustment of a grid.

Usage: bench_gama.py INERTC INERTC_SIM WORKDIR [LINES [REPETITIONS]]

gama-local is found through the environment variable GAMA_LOCAL (the executable's path), else
on PATH; without it the bench is skipped (exit status 77). It is a peer for measurement only,
built from source apart from this repository (README, "Speed, memory and threads"); nothing of
it is linked or copied here.

Two decks of the grid course (inertc-sim --course grid --lines LINES --seed 5, default 70), both
adjusted without system parameters (*AS*---------, inertc-sim --scheme NONE), the only model
gama-local can express (coordinate differences, tests/bench/deck_to_gama.py):
  none  --truth-scheme NONE: readings without system-parameter errors, a model that fits;
  unmodelled  the default truth scheme (DCA): the deck of the earlier comparison, the clean grid
        of `inertc-sim --course grid --lines 70 --seed 5 --scheme AAA` with its *AS* card
        replaced, its parameters' errors left unmodelled (variance of unit weight 1,168 there).
Each is converted to gama-local's XML, and the two programs' adjustments are checked to agree
(the same observations, unknowns and degrees of freedom, V'PV to 1e-6 relative, every adjusted
coordinate to 0.1 mm; exit status 1 otherwise). Then timed, REPETITIONS (default 3) runs each,
the smallest wall time kept, processor time beside it:
  inertc       the deck with the full default listing (SNOOP=REPORT);
  inertc OFF   the same deck with *OP*SNOOP=OFF;
  gama-local   the XML with its text listing (--text) and its XML results (--xml, covariances of
               each point's own three coordinates: --cov-band 2, as inertc's station ellipses).
The figures and the ratios gama-local / inertc are printed and written to WORKDIR/bench_gama.json.
Standard library only.
"""
import json
import math
import os
import resource
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import deck_to_gama  # noqa: E402

SKIP = 77


def gama_local():
    path = os.environ.get("GAMA_LOCAL")
    if path:
        if os.path.isfile(path) and os.access(path, os.X_OK):
            return path
        sys.stderr.write("bench_gama: GAMA_LOCAL=%s is not an executable\n" % path)
        return None
    return shutil.which("gama-local")


def with_snoop_off(deck_text):
    """The deck with *OP*SNOOP=OFF as the card after its title."""
    lines = deck_text.split("\n")
    for k, line in enumerate(lines):
        if line[6:10] == "*AA*":
            lines.insert(k + 1, "      *OP*SNOOP=OFF")
            return "\n".join(lines)
    raise ValueError("no *AA* card")


def timed(command, stdout_path=None):
    """Wall seconds and processor seconds (user + system of the child) of one run."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    with open(stdout_path or os.devnull, "wb") as out:
        result = subprocess.run(command, stdout=out, stderr=subprocess.PIPE)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if result.returncode != 0:
        sys.stderr.write(result.stderr.decode(errors="replace"))
        raise RuntimeError("%s exited with status %d" % (" ".join(command), result.returncode))
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def best_of(repetitions, command, stdout_path=None):
    runs = [timed(command, stdout_path) for _ in range(repetitions)]
    return {"wall_s": min(r[0] for r in runs), "cpu_s": min(r[1] for r in runs),
            "walls_s": [round(r[0], 3) for r in runs]}


def gama_results(path):
    """Counts, [pvv] and the adjusted coordinates (id -> x, y, z) of gama-local's XML."""
    root = ET.parse(path).getroot()
    ns = root.tag.split("}")[0] + "}" if root.tag.startswith("{") else ""

    def find(element, name):
        return element.find(".//" + ns + name)

    eq = find(root, "project-equations")
    out = {"observations": int(find(eq, "equations").text),
           "unknowns": int(find(eq, "unknowns").text),
           "degrees_of_freedom": int(find(eq, "degrees-of-freedom").text),
           "vtpv": float(find(eq, "sum-of-squares").text), "points": {}}
    adjusted = find(find(root, "coordinates"), "adjusted")
    for point in adjusted.findall(ns + "point"):
        values = {child.tag[len(ns):]: child.text for child in point}
        out["points"][values["id"]] = tuple(float(values[c]) for c in ("x", "y", "z"))
    return out


def agreement(inertc_json, gama_xml, origin):
    """The two adjustments compared: the check printed in the bench's output."""
    a = json.load(open(inertc_json))["adjustments"][0]
    g = gama_results(gama_xml)
    largest = [0.0, 0.0, 0.0]
    where = [None, None, None]
    local = {}
    for s in a["stations"]:
        x = (math.radians(s["latitude_deg"]) - origin["phi0"]) * origin["m0"]
        y = deck_to_gama.longitude_difference(math.radians(s["longitude_deg"]),
                                              origin["lambda0"]) * origin["n0_cos_phi0"]
        local[str(s["ssn"])] = (x, y, s["elevation_m"])
        gx, gy, gz = g["points"][str(s["ssn"])]
        for c, d in enumerate((gx - x, gy - y, gz - s["elevation_m"])):
            if abs(d) > largest[c]:
                largest[c], where[c] = abs(d), s["ssn"]
    # Three stations spread through the deck, both programs' coordinates in gama's local system.
    sample = [str(s["ssn"]) for s in a["stations"][len(a["stations"]) // 6::
                                                 max(1, len(a["stations"]) // 3)]][:3]
    rel = abs(g["vtpv"] - a["vtpv"]) / a["vtpv"]
    check = {
        "observations": [a["observations"], g["observations"]],
        "unknowns": [a["unknowns"], g["unknowns"]],
        "degrees_of_freedom": [a["degrees_of_freedom"], g["degrees_of_freedom"]],
        "vtpv": [a["vtpv"], g["vtpv"]],
        "vtpv_relative_difference": rel,
        "variance_of_unit_weight": a["variance_of_unit_weight"],
        "stations_compared": len(a["stations"]),
        "largest_difference_m": {"north": largest[0], "east": largest[1], "up": largest[2]},
        "largest_at_ssn": {"north": where[0], "east": where[1], "up": where[2]},
        "sample": {ssn: {"inertc_xyz_m": local[ssn], "gama_xyz_m": g["points"][ssn]}
                   for ssn in sample},
    }
    check["agree"] = (check["observations"][0] == check["observations"][1]
                      and check["unknowns"][0] == check["unknowns"][1]
                      and check["degrees_of_freedom"][0] == check["degrees_of_freedom"][1]
                      and rel < 1e-6 and max(largest) < 1e-4
                      and len(g["points"]) == len(a["stations"]))
    return check


def main(argv):
    if len(argv) < 4:
        sys.stderr.write(__doc__.split("\n\n")[1] + "\n")
        return 64
    inertc, sim, work = argv[1], argv[2], argv[3]
    lines = int(argv[4]) if len(argv) > 4 else 70
    repetitions = int(argv[5]) if len(argv) > 5 else 3
    gama = gama_local()
    if not gama:
        print("bench_gama: skipped: gama-local not found (set GAMA_LOCAL to its path or put it on "
              "PATH; README, \"Speed, memory and threads\", says how it was built for the "
              "figures there)")
        return SKIP
    os.makedirs(work, exist_ok=True)
    version = subprocess.run([gama, "--version"], capture_output=True, text=True).stdout.split("\n")[0]
    with open("/proc/loadavg") as f:
        load_before = f.read().split()[:3]
    print("gama-local: %s (%s)" % (gama, version.strip()))
    print("grid %d x %d, seed 5, %d repetitions each, smallest wall time; load before %s" %
          (lines, lines, repetitions, " ".join(load_before)))
    report = {"lines": lines, "repetitions": repetitions, "gama_local": gama,
              "gama_version": version.strip(), "load_before": load_before, "decks": {}}
    ok = True
    for name, truth in (("none", ["--truth-scheme", "NONE"]), ("unmodelled", [])):
        deck_path = os.path.join(work, "grid-%s.dat" % name)
        off_path = os.path.join(work, "grid-%s-off.dat" % name)
        xml_path = os.path.join(work, "grid-%s.xml" % name)
        origin_path = os.path.join(work, "grid-%s.origin.json" % name)
        sim_command = [sim, "--course", "grid", "--lines", str(lines), "--seed", "5"] + truth + [
            "--scheme", "NONE"]
        deck = subprocess.run(sim_command, capture_output=True, text=True, check=True).stdout
        with open(deck_path, "w") as f:
            f.write(deck)
        with open(off_path, "w") as f:
            f.write(with_snoop_off(deck))
        text, origin = deck_to_gama.convert(deck_to_gama.read_deck(deck_path))
        with open(xml_path, "w") as f:
            f.write(text)
        with open(origin_path, "w") as f:
            json.dump(origin, f)
        gama_text = os.path.join(work, "grid-%s.gama.txt" % name)
        gama_xml = os.path.join(work, "grid-%s.gama.xml" % name)
        gama_command = [gama, xml_path, "--text", gama_text, "--xml", gama_xml,
                        "--cov-band", "2"]
        times = {
            "inertc": best_of(repetitions, [inertc, deck_path],
                              os.path.join(work, "grid-%s.lst" % name)),
            "inertc_snoop_off": best_of(repetitions, [inertc, off_path],
                                        os.path.join(work, "grid-%s-off.lst" % name)),
            "gama_local": best_of(repetitions, gama_command),
        }
        # The agreement check, untimed: inertc's JSON (SNOOP=OFF: the same adjustment, since
        # REPORT changes no result of the adjustment of all readings) against gama-local's XML.
        inertc_json = os.path.join(work, "grid-%s.json" % name)
        subprocess.run([inertc, "--json", inertc_json, off_path], stdout=subprocess.DEVNULL,
                       check=True)
        check = agreement(inertc_json, gama_xml, origin)
        ok = ok and check["agree"]
        g = times["gama_local"]["wall_s"]
        ratios = {"listing": g / times["inertc"]["wall_s"],
                  "snoop_off": g / times["inertc_snoop_off"]["wall_s"],
                  "listing_cpu": times["gama_local"]["cpu_s"] / times["inertc"]["cpu_s"],
                  "snoop_off_cpu": times["gama_local"]["cpu_s"] / times["inertc_snoop_off"]["cpu_s"]}
        report["decks"][name] = {"command": " ".join(["inertc-sim"] + sim_command[1:]),
                                 "times": times, "ratios": ratios, "agreement": check}
        print("\ndeck %s: %s" % (name, report["decks"][name]["command"]))
        print("  agreement: observations %d / %d, unknowns %d / %d, DF %d / %d (inertc / gama)" %
              tuple(check["observations"] + check["unknowns"] + check["degrees_of_freedom"]))
        print("             V'PV %.9g / %.9g, relative difference %.2e; variance of unit weight %.6g"
              % (check["vtpv"][0], check["vtpv"][1], check["vtpv_relative_difference"],
                 check["variance_of_unit_weight"]))
        d = check["largest_difference_m"]
        print("             largest coordinate difference of %d stations: north %.2e m, east "
              "%.2e m, up %.2e m: %s" % (check["stations_compared"], d["north"], d["east"],
                                          d["up"], "AGREE" if check["agree"] else "DISAGREE"))
        for ssn, xyz in check["sample"].items():
            print("             station %-5s inertc x y z %s m" % (
                ssn, " ".join("%.5f" % v for v in xyz["inertc_xyz_m"])))
            print("                   gama-local x y z %s m" % " ".join(
                "%.5f" % v for v in xyz["gama_xyz_m"]))
        for key, label in (("inertc", "inertc, default listing"),
                           ("inertc_snoop_off", "inertc, SNOOP=OFF"),
                           ("gama_local", "gama-local --text --xml")):
            t = times[key]
            print("  %-26s wall %7.2f s  processor %7.2f s  (runs %s)" %
                  (label, t["wall_s"], t["cpu_s"], ", ".join("%.2f" % w for w in t["walls_s"])))
        print("  gama-local / inertc: %.1fx with the listing, %.1fx with SNOOP=OFF (wall); "
              "%.1fx, %.1fx (processor)" % (ratios["listing"], ratios["snoop_off"],
                                             ratios["listing_cpu"], ratios["snoop_off_cpu"]))
    with open("/proc/loadavg") as f:
        report["load_after"] = f.read().split()[:3]
    print("\nload after %s" % " ".join(report["load_after"]))
    with open(os.path.join(work, "bench_gama.json"), "w") as f:
        json.dump(report, f, indent=1)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
