#!/usr/bin/python3
"""The printed HTML page of `inertc --html`: no table row cut, by Chromium's own print.

Usage: check_html_print.py [--probe-cut] INERTC DATA_DIR WORK_DIR

Makes the page of data/arizona.dat and prints a copy of it to PDF twice, on letter by
`chromium --print-to-pdf` and on A4 by the DevTools protocol's Page.printToPDF (cdp_pipe.py),
then reads each PDF's text per page with poppler's pdftotext. The copy is the page with a
script added that marks every body row of every table: a token "#R<k>#" in its first cell's top
left corner and "#E<k>#" in its last cell's bottom right corner (k the row's number in the page),
and "#H<t>#" in the first heading cell of table t, each in 1 px type and out of the flow
(absolutely placed), so that the marks leave the layout they check as it is. A cell is as tall
as its row, so the two tokens are at the row's top and its bottom; the last cell ends at the
row's right edge. Then:
 - no row is cut between two pages: both tokens of row k are on one page (a row whose lines
   are split puts its #R and #E on two pages);
 - every row is printed whole: each row's #R and #E are printed once, so no column runs past
   the paper's edge (the last cell's corner would be cut off) and no collapsed (<details>) table
   is left out;
 - a table carried over to the next page repeats its heading there: every page holding a row
   of table t holds #H<t>.
Two marks a row, not two a cell: a mark in every cell of the page's ~4,400 rows made Chromium's
renderer take gigabytes and minutes to lay out and print the page.

With --probe-cut, one row of the first long table is made taller than a page, which no
printer can keep whole: the check of cut rows must then fail and the script exits 0 only if it
does (CTest's html_print_check_sees_a_cut_row), so that the marks are shown to see a cut.

Exit 77 (CTest's skip) with a message when no Chromium, no html5lib or no pdftotext is
installed: Debian `chromium`, `python3-html5lib` and `poppler-utils`, test dependencies in
cmake/debian-packages-test.txt.
"""

import collections
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_html_page as browser_page  # noqa: E402  (skips without Chromium or html5lib)
import cdp_pipe  # noqa: E402
import html5lib  # noqa: E402

check = browser_page.check

PDFTOTEXT = shutil.which("pdftotext")
if not PDFTOTEXT:
    browser_page.skip("pdftotext is not installed (apt-get install poppler-utils), so the "
                      "printed page is not read back")

# Marks every row and table heading (see above); the page's own script is left as it is.
MARK = """<script>
(function () {
  "use strict";
  // Out of the flow, so that the marks take no room and the layout is the page's own: in the
  // top left corner of the cell and in its bottom right corner.
  function mark(cell, text, corner) {
    var span = document.createElement("span");
    span.style.cssText = "position: absolute; font-size: 1px; line-height: 1px; " +
                         "white-space: nowrap; " + corner;
    span.textContent = text;
    cell.style.position = "relative";
    cell.appendChild(span);
  }
  var k = 0, probe = PROBE;
  document.querySelectorAll("table").forEach(function (table, t) {
    var heading = table.querySelector("thead th");
    if (heading) mark(heading, "#H" + t + "#", "left: 0; top: 0");
    table.querySelectorAll("tbody > tr").forEach(function (tr) {
      if (k === probe) tr.cells[0].insertAdjacentHTML("beforeend", "<br>probe".repeat(300));
      if (tr.cells.length) {
        mark(tr.cells[0], "#R" + k + "#", "left: 0; top: 0");
        mark(tr.cells[tr.cells.length - 1], "#E" + k + "#", "right: 0; bottom: 0");
      }
      ++k;
    });
  });
})();
</script>
"""


def rows_of(page):
    """(table number, cells) of every body row of the page, in the order the script numbers
    them."""
    tree = html5lib.parse(open(page, "rb").read(), namespaceHTMLElements=False)
    rows = []
    for t, table in enumerate(tree.iter("table")):
        for body in table.findall("tbody"):
            for tr in body.findall("tr"):
                rows.append((t, len([c for c in tr if c.tag in ("td", "th")])))
    return rows


def probed_row(rows):
    """The middle row of the table with the most rows: the one --probe-cut makes too tall."""
    count = collections.Counter(t for t, _ in rows)
    table = max(count, key=lambda t: (count[t], -t))
    ks = [k for k, (t, _) in enumerate(rows) if t == table]
    return ks[len(ks) // 2]


def check_pdf(label, pdf, rows):
    text = subprocess.run([PDFTOTEXT, "-enc", "UTF-8", pdf, "-"], check=True,
                          capture_output=True).stdout.decode("utf-8", "replace")
    pages = text.split("\f")
    if pages and not pages[-1].strip():
        pages.pop()
    on_pages = collections.defaultdict(set)
    starts, ends = collections.Counter(), collections.Counter()
    headings = collections.defaultdict(set)  # table -> pages with its heading
    for p, page_text in enumerate(pages):
        for kind, n in re.findall(r"#([REH])(\d+)#", page_text):
            n = int(n)
            if kind == "H":
                headings[n].add(p)
                continue
            on_pages[n].add(p)
            (starts if kind == "R" else ends)[n] += 1
    check(len(pages) > 1, label + ": %d pages" % len(pages))
    cut = [k for k, where in on_pages.items() if len(where) > 1]
    check(not cut, label + ": no row cut between two pages (%d rows printed, %d cut: rows %s)"
          % (len(on_pages), len(cut), cut[:5]))
    short = [k for k in range(len(rows)) if starts[k] != 1 or ends[k] != 1]
    check(not short, label + ": every one of the %d rows printed whole, %d rows short: %s"
          % (len(rows), len(short),
             ["row %d of table %d: %d beginnings, %d ends" % (k, rows[k][0], starts[k], ends[k])
              for k in short[:3]]))
    missing = sorted({(rows[k][0], p) for k, where in on_pages.items() if k < len(rows)
                      for p in where if p not in headings[rows[k][0]]})
    check(not missing, label + ": every page of a table repeats its heading, missing on "
          "(table, page): %s" % missing[:5])
    return cut


def main():
    arguments = sys.argv[1:]
    probe_cut = arguments[:1] == ["--probe-cut"]
    if probe_cut:
        arguments = arguments[1:]
    inertc, data_dir, work = arguments[:3]
    os.makedirs(work, exist_ok=True)
    page = os.path.join(work, "arizona.html")
    subprocess.run([inertc, "--html", page, os.path.join(data_dir, "arizona.dat")], check=True,
                   env=dict(os.environ, SOURCE_DATE_EPOCH="0"), stdout=subprocess.DEVNULL)
    source = open(page, encoding="utf-8").read()
    check(source.count("</body>") == 1, "the page has one end of body for the marks")
    rows = rows_of(page)
    print("%d body rows in %d tables" % (len(rows), len({t for t, _ in rows})))
    probe = probed_row(rows) if probe_cut else -1
    marked = os.path.join(work, "arizona-marked.html")
    with open(marked, "w", encoding="utf-8") as out:
        out.write(source.replace("</body>", MARK.replace("PROBE", str(probe)) + "</body>"))

    letter = os.path.join(work, "arizona-letter.pdf")
    if os.path.exists(letter):
        os.remove(letter)
    browser_page.chromium(work, marked, "--print-to-pdf=" + letter, "--no-pdf-header-footer",
                          timeout=900)
    cut = []
    if check(os.path.exists(letter), "letter: chromium --print-to-pdf wrote " + letter):
        cut = check_pdf("letter (--print-to-pdf)", letter, rows)

    if probe_cut:
        # One print shows it: the A4 one checks the same marks.
        seen = probe in cut
        print("probe: row %d of table %d made taller than a page; the check of cut rows %s"
              % (probe, rows[probe][0], "saw it" if seen else "DID NOT see it"))
        return 0 if seen else 1

    a4 = os.path.join(work, "arizona-a4.pdf")
    with cdp_pipe.Browser(browser_page.CHROMIUM, browser_page.FLAGS, work, 900) as browser:
        browser.open(marked)
        data = browser.pdf(210 / 25.4, 297 / 25.4)
    with open(a4, "wb") as out:
        out.write(data)
    check_pdf("A4 (Page.printToPDF)", a4, rows)

    if browser_page.failures:
        print("%d checks failed" % len(browser_page.failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
