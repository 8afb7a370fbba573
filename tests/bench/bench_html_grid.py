#!/usr/bin/python3
"""How long headless Chromium takes to render the `inertc --html` page of a grid.

Usage: bench_html_grid.py INERTC INERTC_SIM WORK_DIR [LINES...]   (default 40)

For each N: `inertc-sim --course grid --lines N --seed 5 --scheme AAA`, adjusted with
`inertc --html`; then Chromium (the flags of tests/browser/check_html_page.py, a fresh profile
each time) takes a 1280 x 2000 screenshot of the page, which needs the whole page parsed, laid
out and painted, three times, and the same of an empty page, whose time is Chromium's own start
and stop. Printed: the page's size, the wall time of each (the smallest of three) and their
difference, the page's own time, which the 10 s target is about, and the processor time of all
the browser's processes, which a loaded machine does not stretch as it does the wall time.
Skipped (77) without Chromium.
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


def processes_of(profile):
    """The processor seconds so far of every process whose command line names `profile`."""
    ticks = os.sysconf("SC_CLK_TCK")
    seen = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open("/proc/%s/cmdline" % pid, "rb") as f:
                if profile.encode() not in f.read():
                    continue
            with open("/proc/%s/stat" % pid) as f:
                fields = f.read().rsplit(")", 1)[1].split()
            seen[pid] = (int(fields[11]) + int(fields[12])) / ticks
        except OSError:
            continue
    return seen


def render(chromium, work, page):
    """Wall seconds of a screenshot, and the processor seconds of all of Chromium's processes
    (browser, renderer, GPU, utility: sampled every 20 ms from /proc, since the renderer is
    not a child whose time the browser collects)."""
    profile = tempfile.mkdtemp(prefix="profile-", dir=work)
    png = os.path.join(work, "shot.png")
    if os.path.exists(png):
        os.remove(png)
    start = time.monotonic()
    process = subprocess.Popen([chromium, *FLAGS, "--user-data-dir=" + profile,
                                "--screenshot=" + png, "file://" + os.path.abspath(page)],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    cpu = {}
    while process.poll() is None:
        cpu.update(processes_of(profile))
        time.sleep(0.02)
        if time.monotonic() - start > 600:
            process.kill()
            raise SystemExit("Chromium took over 600 s on " + page)
    wall = time.monotonic() - start
    shutil.rmtree(profile, ignore_errors=True)
    if not os.path.exists(png) or os.path.getsize(png) == 0:
        raise SystemExit("no screenshot of " + page)
    return wall, sum(cpu.values())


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
              "page), %.2f s processor (%.2f s above it); within 10 s of wall time: %s"
              % (n, n, n * n, os.path.getsize(page) / 1e6, wall, wall - base[0], processor,
                 processor - base[1], "yes" if wall <= 10.0 else "no"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
