#!/usr/bin/python3
"""How long headless Chromium takes to render the `inertc --html` page of a grid.

Usage: bench_html_grid.py INERTC INERTC_SIM WORK_DIR [LINES...]   (default 40)

For each N: `inertc-sim --course grid --lines N --seed 5 --scheme AAA`, adjusted with
`inertc --html`; then Chromium (the flags of tests/browser/check_html_page.py, a fresh profile
each time) takes a 1280 x 2000 screenshot of the page, which needs the whole page parsed, laid
out and painted, three times, and the same of an empty page, whose time is Chromium's own start
and stop. Printed: the page's size, the wall time of each (the smallest of three) and their
difference, the page's own time, which the 10 s target is about, and the processor time of the
browser's processes. Skipped (77) without Chromium.
"""

import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-extensions", "--hide-scrollbars", "--window-size=1280,2000"]


def chromium_program():
    for name in ("chromium", "chromium-headless-shell", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def render(chromium, work, page):
    profile = tempfile.mkdtemp(prefix="profile-", dir=work)
    png = os.path.join(work, "shot.png")
    if os.path.exists(png):
        os.remove(png)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    subprocess.run([chromium, *FLAGS, "--user-data-dir=" + profile, "--screenshot=" + png,
                    "file://" + os.path.abspath(page)], capture_output=True, timeout=600)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    shutil.rmtree(profile, ignore_errors=True)
    if not os.path.exists(png) or os.path.getsize(png) == 0:
        raise SystemExit("no screenshot of " + page)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main():
    chromium = chromium_program()
    if not chromium:
        print("SKIPPED: no Chromium is installed (apt-get install chromium)")
        return 77
    inertc, sim, work = sys.argv[1:4]
    sizes = [int(n) for n in sys.argv[4:]] or [40]
    os.makedirs(work, exist_ok=True)
    empty = os.path.join(work, "empty.html")
    with open(empty, "w") as out:
        out.write("<!DOCTYPE html><html lang=\"en\"><title>empty</title><p>empty</p></html>\n")
    load = os.getloadavg()[0]
    print("load average %.1f on %d processors" % (load, os.cpu_count()))
    base = min(render(chromium, work, empty) for _ in range(3))
    print("empty page: %.2f s wall, %.2f s processor" % base)
    for n in sizes:
        deck = os.path.join(work, "grid%d.dat" % n)
        page = os.path.join(work, "grid%d.html" % n)
        with open(deck, "w") as out:
            subprocess.run([sim, "--course", "grid", "--lines", str(n), "--seed", "5",
                            "--scheme", "AAA"], check=True, stdout=out)
        subprocess.run([inertc, "--html", page, deck], check=True, stdout=subprocess.DEVNULL,
                       env=dict(os.environ, SOURCE_DATE_EPOCH="0"))
        runs = [render(chromium, work, page) for _ in range(3)]
        wall, processor = min(runs)
        print("%d x %d grid: %d stations, page %.1f MB: %.2f s wall (%.2f s above the empty "
              "page), %.2f s processor; within 10 s: %s"
              % (n, n, n * n, os.path.getsize(page) / 1e6, wall, wall - base[0], processor,
                 "yes" if wall <= 10.0 else "no"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
