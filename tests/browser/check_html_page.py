#!/usr/bin/python3
"""The HTML page of `inertc --html` in a real browser: headless Chromium.

Usage: check_html_page.py INERTC INERTC_SIM DATA_DIR WORK_DIR

Makes the page of data/arizona.dat and that of a simulated Arizona deck with a blunder planted
(10 MDB in the third reading of leg 7, by inertc-sim, whose truth file names the card's deck
line), then for each: html5lib parses the file without an error; Chromium loads it with no
console message (the page logs none, so any is an error); the DOM Chromium dumps holds the
summary, every section the page lists, one data-ssn row per station of the JSON and the map; the
page's script ran (it titles the sortable headings); a screenshot 1280 px wide is not blank;
the planted deck's suspect line is named in the summary and its link resolves to a row; and
Chromium prints the Arizona page to a PDF of several pages. With the page's scripts off
(Chromium's --dump-dom runs script itself and gives nothing then, so the DOM is read over the
DevTools protocol, cdp_pipe.py), the document Chromium built holds the same summary, sections,
tables, station rows and map: nothing of the page is made by its script, which did not run.
(check_html_print.py prints the page and checks that no table row is cut.)

Exit 77 (CTest's skip) with a message when no Chromium or no html5lib is installed: Debian
`chromium` and `python3-html5lib`, test dependencies in cmake/debian-packages.txt.
"""

import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp_pipe  # noqa: E402

SKIP = 77


def skip(why):
    print("SKIPPED: " + why)
    sys.exit(SKIP)


try:
    import html5lib
except ImportError:
    skip("python3-html5lib is not installed (apt-get install python3-html5lib)")


def chromium_program():
    given = os.environ.get("INERTC_CHROMIUM")
    if given:
        return given
    for name in ("chromium", "chromium-headless-shell", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


CHROMIUM = chromium_program()
if not CHROMIUM:
    skip("no Chromium is installed (apt-get install chromium), so the page is not loaded in "
         "a browser")

# Without these the sandbox's refused connections (updates, sync, QUIC) slow every start.
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-extensions", "--hide-scrollbars", "--enable-logging=stderr", "--v=0"]

failures = []


def check(condition, what):
    print(("ok     " if condition else "FAILED ") + what)
    if not condition:
        failures.append(what)
    return condition


def chromium(work, page, *arguments, timeout=120):
    profile = tempfile.mkdtemp(prefix="profile-", dir=work)
    try:
        done = subprocess.run([CHROMIUM, *FLAGS, "--user-data-dir=" + profile, *arguments,
                               "file://" + os.path.abspath(page)],
                              capture_output=True, timeout=timeout)
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    return done.stdout, done.stderr.decode("utf-8", "replace")


def console_messages(log):
    return [line for line in log.splitlines() if ":CONSOLE" in line]


def png_is_not_blank(path, width):
    """The PNG's width, and whether its pixels are not all of one colour."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return False, 0
    at, idat, header = 8, b"", None
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        chunk = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"IDAT":
            idat += chunk
        at += 12 + length
    w, h, depth, colour = header[0], header[1], header[2], header[3]
    channels = {2: 3, 6: 4}.get(colour, 1)
    stride = w * channels * depth // 8
    raw = zlib.decompress(idat)
    # Unfilter the rows (PNG filter types 0-4) and collect the distinct pixels.
    previous = bytearray(stride)
    pixels = set()
    bpp = max(1, channels * depth // 8)
    for row in range(h):
        start = row * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = previous[i]
            c = previous[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        if row % 8 == 0:
            for i in range(0, stride, bpp * 4):
                pixels.add(bytes(line[i:i + bpp]))
        previous = line
    return len(pixels) > 8 and w == width, w


def content(tree):
    """What the page shows, element by element: the summary's text, the ids of the sections,
    each table's id, headings and rows (the text of every cell), the station rows and the
    map's stations and ellipses."""
    def words(e):
        return " ".join("".join(e.itertext()).split())
    ids = {e.get("id"): e for e in tree.iter() if e.get("id")}
    summary = words(ids["summary"]) if "summary" in ids else None
    sections = sorted(i for i in ids if i.startswith("section-"))
    tables = [(t.get("id"), [words(th) for th in t.iter("th")],
               [[words(c) for c in tr if c.tag in ("td", "th")] for tr in t.iter("tr")])
              for t in tree.iter("table")]
    stations = sorted(tr.get("data-ssn") for tr in tree.iter("tr") if tr.get("data-ssn"))
    svg = ids.get("network-map")
    drawn = (len([a for a in svg.iter() if a.get("data-ssn")]),
             len([e for e in svg.iter() if e.tag.endswith("ellipse")])) if svg is not None \
        else None
    return summary, sections, tables, stations, drawn


def check_without_scripts(work, label, page, scripted_tree, station_count):
    """The page loaded with its scripts off shows what it shows with them on."""
    with cdp_pipe.Browser(CHROMIUM, FLAGS + ["--window-size=1280,1024"], work, 300) as browser:
        browser.open(page, scripts=False)
        dom = browser.dom()
    tree = html5lib.parse(dom, namespaceHTMLElements=False)
    check(not any(th.get("title") for th in tree.iter("th")),
          label + ", scripts off: the page's script did not run (no heading titled)")
    summary, sections, tables, stations, drawn = content(tree)
    with_scripts = content(scripted_tree)
    check(summary and summary == with_scripts[0],
          label + ", scripts off: the summary, as with scripts (%d characters)"
          % len(summary or ""))
    check(len(sections) >= 8 and sections == with_scripts[1],
          label + ", scripts off: the %d sections" % len(sections))
    # Headings and rows cell by cell; the script's sorting titles are attributes, not text.
    check(tables == with_scripts[2] and len(tables) > 10,
          label + ", scripts off: the %d tables, every heading and cell as with scripts (%d rows)"
          % (len(tables), sum(len(t[2]) for t in tables)))
    check(len(stations) == station_count and stations == with_scripts[3],
          label + ", scripts off: one data-ssn row per station (%d)" % len(stations))
    check(drawn is not None and drawn == with_scripts[4] and drawn[0] >= station_count,
          label + ", scripts off: the map, its stations and ellipses %s" % (drawn,))


def check_page(work, label, page, json_path, planted_line=None, pdf=False):
    print("--- " + label + ": " + page)
    source = open(page, "rb").read()
    parser = html5lib.HTMLParser()
    parser.parse(source)
    check(not parser.errors, label + ": html5lib parses the page without an error " +
          str(parser.errors[:3]))
    document = json.load(open(json_path))
    stations = document["adjustments"][0]["stations"]

    dom, log = chromium(work, page, "--dump-dom", "--window-size=1280,1024")
    messages = console_messages(log)
    check(not messages, label + ": no console message " + str(messages[:3]))
    tree = html5lib.parse(dom, namespaceHTMLElements=False)
    ids = {e.get("id"): e for e in tree.iter() if e.get("id")}
    check("summary" in ids and ids["summary"].tag == "section", label + ": the summary")
    listed = [int(m) for m in re.findall(r'href="#section-(\d+)"', dom.decode())]
    check(len(listed) >= 8, label + ": the contents list the sections (%d)" % len(set(listed)))
    check(all(("section-%d" % n) in ids and ids["section-%d" % n].tag == "section"
              for n in listed), label + ": every section the page links to is a <section>")
    rows = [e for e in tree.iter("tr") if e.get("data-ssn")]
    check(len(rows) == len(stations) and
          sorted(int(r.get("data-ssn")) for r in rows) == sorted(s["ssn"] for s in stations),
          label + ": one data-ssn row per station of the JSON (%d of %d)"
          % (len(rows), len(stations)))
    svg = ids.get("network-map")
    check(svg is not None and svg.tag.endswith("svg") and
          len([e for e in svg.iter() if e.tag.endswith("ellipse")]) >= len(stations),
          label + ": the network map, an ellipse per station")
    check(any(th.get("title") == "sort by this column" for th in tree.iter("th")),
          label + ": the page's script ran")
    check_without_scripts(work, label, page, tree, len(stations))
    if planted_line is not None:
        target = "#line-%d" % planted_line
        summary_links = [a for a in ids["summary"].iter("a") if a.get("href") == target]
        check(bool(summary_links) and "LINE %d" % planted_line in summary_links[0].text,
              label + ": the summary names the planted line %d and links it" % planted_line)
        row = ids.get("line-%d" % planted_line)
        check(row is not None and row.tag == "tr", label + ": its link resolves to a row")

    png = os.path.join(work, label + ".png")
    _, log = chromium(work, page, "--screenshot=" + png, "--window-size=1280,2000")
    blank_ok, width = png_is_not_blank(png, 1280)
    check(blank_ok, label + ": the screenshot is 1280 px wide (%d) and not blank" % width)
    if not pdf:
        return
    pdf = os.path.join(work, label + ".pdf")
    _, log = chromium(work, page, "--print-to-pdf=" + pdf, "--no-pdf-header-footer", timeout=600)
    data = open(pdf, "rb").read() if os.path.exists(pdf) else b""
    pages = len(re.findall(rb"/Type\s*/Page[^s]", data))
    check(data.startswith(b"%PDF") and pages > 1, label + ": printed to a PDF of %d pages" % pages)


def main():
    inertc, sim, data_dir, work = sys.argv[1:5]
    os.makedirs(work, exist_ok=True)
    env = dict(os.environ, SOURCE_DATE_EPOCH="0")
    arizona = os.path.join(work, "arizona.html")
    arizona_json = os.path.join(work, "arizona.json")
    subprocess.run([inertc, "--html", arizona, "--json", arizona_json,
                    os.path.join(data_dir, "arizona.dat")], check=True, env=env,
                   stdout=subprocess.DEVNULL)
    check_page(work, "arizona", arizona, arizona_json, pdf=True)

    deck = os.path.join(work, "planted.dat")
    truth = os.path.join(work, "planted-truth.json")
    with open(deck, "w") as out:
        subprocess.run([sim, "--course", "arizona", "--seed", "7", "--blunder", "7:3:10MDB",
                        "--truth", truth], check=True, stdout=out)
    line = json.load(open(truth))["blunders"][0]["deck_line"]
    planted = os.path.join(work, "planted.html")
    planted_json = os.path.join(work, "planted.json")
    subprocess.run([inertc, "--html", planted, "--json", planted_json, deck], check=True,
                   env=env, stdout=subprocess.DEVNULL)
    suspects = json.load(open(planted_json))["adjustments"][0]["blunder_detection"]["suspects"]
    check(any(s["deck_line"] == line for s in suspects),
          "planted: the JSON names the planted line %d a suspect" % line)
    check_page(work, "planted", planted, planted_json, line)
    if failures:
        print("%d checks failed" % len(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
