#!/usr/bin/env python3
"""An inertc deck as a GNU Gama gama-local XML adjustment of the same observations and weights.

Usage: deck_to_gama.py DECK OUT.xml [--origin-json ORIGIN.json]

The deck is read as the model without system parameters (its *AS* or *AL* cards are ignored:
give inertc the deck with *AS*---------, nine letters off, for the same model). Each leg's
observations are the latitude, longitude and elevation differences between successive readings
(data/DECK-FORMAT.md), each with the deck's SDLAT, SDLON, SDHGT converted to radians with M and
N cos(phi) at the mean shown latitude of its two readings, as inertc weighs them
(src/solve/observation_equations.cpp). Without parameters such a difference is linear in the
stations' latitude, longitude and elevation, so it is a gama-local coordinate difference (a
<vec>) in the local system

    x = (phi - phi0) M0,  y = (lambda - lambda0) N0 cos(phi0),  z = h      (metres, axes "ne")

of fixed scales M0, N0 cos(phi0) at the stations' mean latitude phi0: dx = dphi M0 and so on,
with the standard deviation SDLAT M0 / M(phi_mid). The weights, and so V'PV, are inertc's exactly,
whatever the scales, and the adjusted x, y, z map back to latitude and longitude through the same
scales. A held station (*FX*) is an observed coordinate (<coordinates>) with its standard errors
(blank: 1 mm; the elevation's by the *80* card's decimals, as Table 1: none 1 m, one 0.1 m, two
or more 0.01 m) converted the same way at its own latitude. Every station is unknown in all three
coordinates (adj="xyz"), as in inertc; gama-local's variances are in mm^2 and its a-priori
standard deviation of unit weight is 1 mm, so its [pvv] is inertc's V'PV.

--origin-json writes phi0, lambda0 (radians) and the two scales (metres per radian), which
gama_check.py needs to compare the two programs' adjusted positions.

Only inertc's own station layout (elevation with an explicit decimal point in columns 70-76) and
the standard or WIDE numbering are read; the decks of inertc-sim are written so. Standard library
only.
"""
import json
import math
import sys


def fail(message):
    sys.stderr.write("deck_to_gama.py: " + message + "\n")
    sys.exit(2)


def angle(digits, hemisphere, line):
    """Radians from DDMMSSsssss or DDDMMSSsssss and N/S/E/W."""
    text = digits.replace(" ", "0")
    if not text.isdigit():
        fail("line %d: not an angle: '%s'" % (line, digits))
    seconds = int(text[-7:]) / 1e5
    minutes = int(text[-9:-7])
    degrees = int(text[:-9])
    value = math.radians(degrees + minutes / 60.0 + seconds / 3600.0)
    if hemisphere in "SW":
        return -value
    if hemisphere not in "NE":
        fail("line %d: hemisphere '%s'" % (line, hemisphere))
    return value


def number(text, line):
    try:
        return float(text)
    except ValueError:
        fail("line %d: not a number: '%s'" % (line, text))


class Ellipsoid:
    def __init__(self, a=6378137.0, inverse_flattening=298.257222101):
        self.a = a
        f = 1.0 / inverse_flattening
        self.e2 = f * (2.0 - f)

    def metres_per_radian(self, phi):
        """M and N cos(phi) (eq. 3.2's conversion of latitude and longitude to metres)."""
        w2 = 1.0 - self.e2 * math.sin(phi) ** 2
        m = self.a * (1.0 - self.e2) / w2**1.5
        n = self.a / math.sqrt(w2)
        return m, n * math.cos(phi)


def longitude_difference(a, b):
    d = a - b
    while d > math.pi:
        d -= 2.0 * math.pi
    while d <= -math.pi:
        d += 2.0 * math.pi
    return d


def read_deck(path):
    with open(path, encoding="ascii") as f:
        raw = f.read().split("\n")
    cards = []
    for k, text in enumerate(raw, start=1):
        if not text.strip() or text.startswith("#"):
            continue
        cards.append((k, text.ljust(80)))
    wide = any(c[6:10] == "*OP*" and "NUMBERS=WIDE" in c[10:].split() for _, c in cards)
    deck = {
        "ellipsoid": Ellipsoid(),
        "sd": [0.1, 0.1, 0.1],
        "stations": {},  # ssn -> (lat, lon, h, decimals)
        "order": [],
        "held": [],  # (ssn, sdlat or None, sdlon or None, sdh or None)
        "legs": [],  # lists of (ssn, lat, lon, h, line)
    }
    for line, c in cards:
        code = c[6:10]
        if code == "*13*":
            deck["ellipsoid"] = Ellipsoid(int(c[50:60]) / 1000.0, int(c[60:70]) / 1e7)
        elif code == "*OP*":
            for token in c[10:].split():
                key, _, value = token.partition("=")
                if key in ("SDLAT", "SDLON", "SDHGT"):
                    deck["sd"][("SDLAT", "SDLON", "SDHGT").index(key)] = number(value, line)
                elif key == "VARIANCE" and number(value, line) != 1.0:
                    fail("line %d: VARIANCE other than 1 is not converted" % line)
        elif code == "*80*":
            ssn = int(c[10:17] if wide else c[10:14])
            elevation = c[69:76].strip()
            if "." not in elevation:
                fail("line %d: only the inertc layout of *80* (explicit decimal point) is read" %
                     line)
            decimals = len(elevation.split(".")[1])
            deck["stations"][ssn] = (angle(c[44:55], c[55], line), angle(c[56:68], c[68], line),
                                     number(elevation, line), decimals)
            deck["order"].append(ssn)
        elif code == "*FX*":
            fields = [c[17:27], c[27:37], c[37:47]] if wide else [c[14:24], c[24:34], c[34:44]]
            ssn = int(c[10:17] if wide else c[10:14])
            deck["held"].append(
                (ssn, *[number(x, line) if x.strip() else None for x in fields]))
        elif code == "*LG*":
            deck["legs"].append([])
        elif code in ("*UP*", "*MK*"):
            if wide:
                ssn, lat, lon, h = int(c[10:17]), (c[26:37], c[37]), (c[38:50], c[50]), c[51:60]
            else:
                ssn, lat, lon, h = int(c[10:14]), (c[23:34], c[34]), (c[35:47], c[47]), c[48:57]
            deck["legs"][-1].append(
                (ssn, angle(*lat, line), angle(*lon, line), number(h, line), line))
    return deck


def held_sds(deck, held):
    ssn, sdlat, sdlon, sdh = held
    decimals = deck["stations"][ssn][3]
    by_precision = 1.0 if decimals == 0 else 0.1 if decimals == 1 else 0.01
    return (0.001 if sdlat is None else sdlat, 0.001 if sdlon is None else sdlon,
            by_precision if sdh is None else sdh)


def convert(deck):
    """The XML text and the local system's origin and scales."""
    ell = deck["ellipsoid"]
    stations = dict(deck["stations"])
    order = list(deck["order"])
    # A new point (in *MK* cards only) starts at its first reading, as inertc positions it.
    for leg in deck["legs"]:
        for ssn, lat, lon, h, _ in leg:
            if ssn not in stations:
                stations[ssn] = (lat, lon, h, 0)
                order.append(ssn)
    phi0 = sum(stations[s][0] for s in order) / len(order)
    lam0 = stations[order[0]][1]
    lam0 += sum(longitude_difference(stations[s][1], lam0) for s in order) / len(order)
    m0, n0 = ell.metres_per_radian(phi0)

    def local(lat, lon, h):
        return (lat - phi0) * m0, longitude_difference(lon, lam0) * n0, h

    out = ['<?xml version="1.0" ?>',
           '<gama-local xmlns="http://www.gnu.org/software/gama/gama-local">',
           '<network axes-xy="ne" angles="left-handed">',
           '<description>converted from an inertc deck by tests/bench/deck_to_gama.py</description>',
           # tol-abs: a deck whose legs drift hundreds of metres (errors left unmodelled) has
           # misclosures far beyond gama-local's default 1000 mm, which it would drop.
           '<parameters sigma-apr="1" conf-pr="0.95" tol-abs="1e12" sigma-act="apriori" />',
           '<points-observations>']
    for ssn in order:
        x, y, z = local(*stations[ssn][:3])
        out.append('<point id="%d" x="%.6f" y="%.6f" z="%.6f" adj="xyz" />' % (ssn, x, y, z))
    if deck["held"]:
        out.append("<coordinates>")
        variances = []
        for held in deck["held"]:
            ssn = held[0]
            lat, lon, h, _ = deck["stations"][ssn]
            m, n = ell.metres_per_radian(lat)
            sds = held_sds(deck, held)
            x, y, z = local(lat, lon, h)
            out.append('<point id="%d" x="%.6f" y="%.6f" z="%.6f" />' % (ssn, x, y, z))
            variances += [(sds[0] * m0 / m * 1e3) ** 2, (sds[1] * n0 / n * 1e3) ** 2,
                          (sds[2] * 1e3) ** 2]
        out.append('<cov-mat dim="%d" band="0">' % len(variances))
        out.append("\n".join("%.12g" % v for v in variances))
        out.append("</cov-mat>")
        out.append("</coordinates>")
    sdlat, sdlon, sdh = deck["sd"]
    observations = 0
    for leg in deck["legs"]:
        if len(leg) < 2:
            continue
        out.append("<vectors>")
        variances = []
        for (si, lati, loni, hi, _), (sj, latj, lonj, hj, _) in zip(leg, leg[1:]):
            m, n = ell.metres_per_radian(0.5 * (lati + latj))
            out.append('<vec from="%d" to="%d" dx="%.6f" dy="%.6f" dz="%.6f" />' %
                       (si, sj, (latj - lati) * m0, longitude_difference(lonj, loni) * n0, hj - hi))
            variances += [(sdlat * m0 / m * 1e3) ** 2, (sdlon * n0 / n * 1e3) ** 2,
                          (sdh * 1e3) ** 2]
        observations += len(variances)
        out.append('<cov-mat dim="%d" band="0">' % len(variances))
        out.append("\n".join("%.12g" % v for v in variances))
        out.append("</cov-mat>")
        out.append("</vectors>")
    out += ["</points-observations>", "</network>", "</gama-local>", ""]
    origin = {"phi0": phi0, "lambda0": lam0, "m0": m0, "n0_cos_phi0": n0,
              "stations": len(order), "differences": observations,
              "held_coordinates": 3 * len(deck["held"])}
    return "\n".join(out), origin


def main(argv):
    if len(argv) not in (3, 5) or (len(argv) == 5 and argv[3] != "--origin-json"):
        sys.stderr.write(__doc__.split("\n\n")[1] + "\n")
        return 64
    text, origin = convert(read_deck(argv[1]))
    with open(argv[2], "w", encoding="utf-8") as f:
        f.write(text)
    if len(argv) == 5:
        with open(argv[4], "w", encoding="utf-8") as f:
            json.dump(origin, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
